// The progress line of a run on a terminal: frames done (of how many, when
// the source knows), frames per second, the time left and the obstacle
// frames so far, redrawn a few times a second on the status line
// (base/status_line.hpp). Whether to show it at all (stderr a terminal, no
// --quiet) is the caller's choice.
#ifndef MONOCLE_OUTPUT_PROGRESS_HPP
#define MONOCLE_OUTPUT_PROGRESS_HPP

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

namespace monocle {

struct ProgressState {
  uint64_t frames = 0;
  std::optional<uint64_t> total;  // frames the source will deliver, when known (files)
  uint64_t obstacle_frames = 0;
  uint64_t dropped_frames = 0;  // shown when not 0 (latest frame wins)
  double elapsed_s = 0.0;
  bool live = false;  // a camera or stream: no end to count down to
};

// The line itself, at most `width` characters (0 = no limit). Files with a
// known total:
//   "monocle  87/150 [###########.........]  58%  41.3 fps  ETA 0:02  obstacles 12"
// files without one, and live sources (frames and rate only, no ETA):
//   "monocle  87 frames  41.3 fps  0:02  obstacles 12"
// followed by "  dropped 40" once the source has dropped frames.
std::string progress_text(const ProgressState& state, size_t width = 0);

class ProgressLine {
 public:
  // Starts the clock. `total` is the number of frames a file will give, if known.
  ProgressLine(std::optional<uint64_t> total, bool live,
               std::chrono::milliseconds interval = std::chrono::milliseconds(250));
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ProgressLine(ProgressLine&&) = delete;
  ProgressLine& operator=(ProgressLine&&) = delete;
  ~ProgressLine();  // finish() if not done yet

  // After each frame; redraws only when `interval` has passed since the last time.
  void update(uint64_t frames, uint64_t obstacle_frames, uint64_t dropped_frames = 0);
  // Draws the final counts once more and ends the line, so what follows
  // (the summary) starts below it.
  void finish();

 private:
  [[nodiscard]] ProgressState state_at(std::chrono::steady_clock::time_point now) const;
  void draw(std::chrono::steady_clock::time_point now);

  std::optional<uint64_t> total_;
  bool live_;
  std::chrono::milliseconds interval_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_drawn_{};
  uint64_t frames_ = 0;
  uint64_t obstacle_frames_ = 0;
  uint64_t dropped_frames_ = 0;
  bool drawn_ = false;
  bool finished_ = false;
};

}  // namespace monocle

#endif
