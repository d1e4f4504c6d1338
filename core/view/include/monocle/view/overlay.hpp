// The overlay video of a run (`monocle run --overlay FILE`): every frame with
// its decision drawn on it (decision banner, agents' regions, the focus of
// expansion) and, in a panel below, each agent's confidence over the last
// seconds. Drawing reads the frame and the record only: it cannot change a
// decision.
#ifndef MONOCLE_VIEW_OVERLAY_HPP
#define MONOCLE_VIEW_OVERLAY_HPP

#include "monocle/decide/decision.hpp"
#include "monocle/view/decision_view.hpp"

#include <opencv2/core.hpp>

#include <cstddef>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

// The last `capacity` frames' confidences, decisions and chosen agents.
class ConfidenceHistory {
 public:
  struct Entry {
    std::vector<double> confidence;  // per agent, in the views' agent order
    bool obstacle = false;
    int chosen = -1;  // index of the chosen agent, -1 for none
  };

  explicit ConfidenceHistory(size_t capacity);
  void add(const DecisionView& view);
  [[nodiscard]] size_t capacity() const noexcept { return capacity_; }
  [[nodiscard]] const std::deque<Entry>& entries() const noexcept {
    return entries_;
  }  // oldest first

 private:
  size_t capacity_;
  std::deque<Entry> entries_;
};

// Frames of history an overlay shows at `fps` (0 = unknown: 30 assumed).
size_t overlay_history_frames(double fps);

// `image` (BGR8 or GRAY8, left untouched) with the decision drawn on it and
// the confidence panel below, into `out` (BGR8; width and height even, as
// video encoders want). `history` should already hold this frame.
void draw_overlay(const cv::Mat& image, const DecisionView& view, const ConfidenceHistory& history,
                  double history_seconds, cv::Mat& out);

// Writes overlay frames with OpenCV's FFmpeg backend: MPEG-4 part 2 ("mp4v")
// in .mp4, Motion JPEG in .avi.
class OverlayVideo {
 public:
  // Checks the name and that the file can be written (a trial open with the
  // codec); throws InputError naming `file` otherwise. The real file is
  // opened at the first frame, when its size is known.
  OverlayVideo(std::filesystem::path file, double fps);
  OverlayVideo(const OverlayVideo&) = delete;
  OverlayVideo& operator=(const OverlayVideo&) = delete;
  OverlayVideo(OverlayVideo&&) = delete;
  OverlayVideo& operator=(OverlayVideo&&) = delete;
  ~OverlayVideo();  // closes the file, so an interrupted run leaves a playable one

  // Draws the frame's overlay and appends it. Throws std::runtime_error
  // naming the file if it cannot be opened at the first frame.
  void write(const cv::Mat& image, const FrameRecord& record);
  // Closes the file and reads it back: the frame count FFmpeg reports for it
  // must be the frames written. OpenCV's VideoWriter::write() reports no
  // error (a full disk or a vanished file is silent), so this is where a
  // failed write shows. Returns what went wrong, naming the file; nothing
  // when all is well or no frame was written.
  [[nodiscard]] std::optional<std::string> close();
  [[nodiscard]] uint64_t frames() const noexcept;
  [[nodiscard]] const std::filesystem::path& file() const noexcept;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace monocle

#endif
