#include "monocle/hardware/video_end.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace monocle {
namespace {

// How far short of the announced duration the last frame may start and the
// file still count as whole: a frame period or two (the last frame lasts
// one), and for variable rates, whose last frame may last longer, a share
// of the duration or a quarter second.
double end_tolerance_s(double fps, double duration_s) {
  return std::max({2.0 / fps, 0.02 * duration_s, 0.25});
}

bool known(double value) {
  return value > 0.0 && std::isfinite(value);
}

}  // namespace

std::optional<std::string> video_cut_short(const VideoEnd& end) {
  if (!known(end.announced_frames)) return std::nullopt;
  const auto decoded = static_cast<double>(end.decoded_frames);
  if (decoded + 1.0 >= end.announced_frames) return std::nullopt;
  const std::string counts = "stopped after " + std::to_string(end.decoded_frames) + " of " +
                             std::to_string(static_cast<uint64_t>(end.announced_frames)) +
                             " frames";
  if (!known(end.announced_fps) || !end.last_frame_s.has_value() ||
      !std::isfinite(*end.last_frame_s)) {
    return counts + ": the file is truncated or a frame does not decode";
  }
  const double duration_s = end.announced_frames / end.announced_fps;
  if (*end.last_frame_s + end_tolerance_s(end.announced_fps, duration_s) >= duration_s) {
    return std::nullopt;  // read to the end: the count was an estimate (variable frame rate)
  }
  return counts + fmt::format(", at {:.2f} s of {:.2f} s", *end.last_frame_s, duration_s) +
         ": the file is truncated or a frame does not decode";
}

}  // namespace monocle
