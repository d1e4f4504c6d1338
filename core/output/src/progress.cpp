#include "monocle/output/progress.hpp"

#include "monocle/base/status_line.hpp"

#include <fmt/format.h>

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace monocle {
namespace {

constexpr size_t kBarWidth = 20;

// "0:07", "12:34", "1:02:03".
std::string clock_text(double seconds) {
  const auto total = static_cast<long>(std::lround(std::max(seconds, 0.0)));
  const long hours = total / 3600;
  const long minutes = (total / 60) % 60;
  const long secs = total % 60;
  if (hours > 0) return fmt::format("{}:{:02}:{:02}", hours, minutes, secs);
  return fmt::format("{}:{:02}", minutes, secs);
}

// Columns of the terminal on stderr, 0 when unknown.
size_t terminal_width() {
  winsize size{};
  if (ioctl(STDERR_FILENO, TIOCGWINSZ, &size) != 0) return 0;
  return size.ws_col;
}

}  // namespace

std::string progress_text(const ProgressState& state, size_t width) {
  const double fps =
      state.elapsed_s > 0.0 ? static_cast<double>(state.frames) / state.elapsed_s : 0.0;
  std::string text;
  if (!state.live && state.total.has_value() && *state.total > 0) {
    const uint64_t total = *state.total;
    const double done =
        std::min(1.0, static_cast<double>(state.frames) / static_cast<double>(total));
    const auto filled = static_cast<size_t>(done * static_cast<double>(kBarWidth));
    const std::string eta = fps > 0.0 && state.frames <= total
                                ? clock_text(static_cast<double>(total - state.frames) / fps)
                                : "-";
    text = fmt::format("monocle {:>{}}/{} [{}{}] {:3.0f}%  {:.1f} fps  ETA {}  obstacles {}",
                       state.frames, fmt::formatted_size("{}", total), total,
                       std::string(filled, '#'), std::string(kBarWidth - filled, '.'), done * 100.0,
                       fps, eta, state.obstacle_frames);
  } else {
    text = fmt::format("monocle {} frames  {:.1f} fps  {}  obstacles {}", state.frames, fps,
                       clock_text(state.elapsed_s), state.obstacle_frames);
  }
  if (state.dropped_frames > 0) text += fmt::format("  dropped {}", state.dropped_frames);
  // A line wider than the terminal wraps, and "\r" then only goes back to the
  // start of its last part.
  if (width > 1 && text.size() >= width) text.resize(width - 1);
  return text;
}

ProgressLine::ProgressLine(std::optional<uint64_t> total, bool live,
                           std::chrono::milliseconds interval)
    : total_(total), live_(live), interval_(interval), start_(std::chrono::steady_clock::now()) {}

ProgressLine::~ProgressLine() {
  try {
    finish();
  } catch (...) {
  }
}

ProgressState ProgressLine::state_at(std::chrono::steady_clock::time_point now) const {
  ProgressState state;
  state.frames = frames_;
  state.total = total_;
  state.obstacle_frames = obstacle_frames_;
  state.dropped_frames = dropped_frames_;
  state.elapsed_s = std::chrono::duration<double>(now - start_).count();
  state.live = live_;
  return state;
}

void ProgressLine::draw(std::chrono::steady_clock::time_point now) {
  status_line::show(progress_text(state_at(now), terminal_width()));
  last_drawn_ = now;
  drawn_ = true;
}

void ProgressLine::update(uint64_t frames, uint64_t obstacle_frames, uint64_t dropped_frames) {
  frames_ = frames;
  obstacle_frames_ = obstacle_frames;
  dropped_frames_ = dropped_frames;
  const auto now = std::chrono::steady_clock::now();
  if (!drawn_ ? now - start_ >= interval_ : now - last_drawn_ >= interval_) draw(now);
}

void ProgressLine::finish() {
  if (finished_) return;
  finished_ = true;
  draw(std::chrono::steady_clock::now());
  status_line::finish();
}

}  // namespace monocle
