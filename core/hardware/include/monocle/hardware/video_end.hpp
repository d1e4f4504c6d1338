// Whether a video file whose decoder stopped was read to its end or cut
// short, from what its container announced. Kept apart from the source so the
// rule can be tested without making files it is about.
#ifndef MONOCLE_HARDWARE_VIDEO_END_HPP
#define MONOCLE_HARDWARE_VIDEO_END_HPP

#include <cstdint>
#include <optional>
#include <string>

namespace monocle {

struct VideoEnd {
  uint64_t decoded_frames = 0;
  double announced_frames = 0.0;  // CAP_PROP_FRAME_COUNT: 0 or not finite when unknown
  double announced_fps = 0.0;     // CAP_PROP_FPS: 0 or not finite when unknown
  // Container time of the last decoded frame, seconds after the first's;
  // none when the container's timestamps were not usable.
  std::optional<double> last_frame_s;
};

// Why the file counts as cut short, or none when it was read to its end.
//
// A container's frame count is an estimate: where the container stores no
// count, the decoder computes duration x frame rate, and for a variable frame
// rate that product is anything (9295 "frames" for 120). So fewer frames than
// announced is only a truncation when time agrees: the last decoded frame is
// well short of the announced duration (count / rate). Without usable
// timestamps or a rate, a shortfall of more than one frame still counts.
[[nodiscard]] std::optional<std::string> video_cut_short(const VideoEnd& end);

}  // namespace monocle

#endif
