// Camera orientation over time from an IMU sidecar CSV (t,pitch_deg,roll_deg),
// linearly interpolated to each frame's timestamp.
#ifndef MONOCLE_HARDWARE_ORIENTATION_TRACK_HPP
#define MONOCLE_HARDWARE_ORIENTATION_TRACK_HPP

#include "monocle/hardware/frame_source.hpp"

#include <filesystem>
#include <string_view>
#include <vector>

namespace monocle {

class OrientationTrack {
 public:
  struct Sample {
    double t = 0.0;
    Orientation orientation;
  };

  // Reads and validates the CSV. Throws InputError naming file:line and the
  // problem (bad header, non-numeric value, time going backwards, ...).
  static OrientationTrack load(const std::filesystem::path& file);
  // Same, from the CSV's text; `file` names it in diagnostics.
  static OrientationTrack parse(std::string_view text, const std::filesystem::path& file);
  explicit OrientationTrack(std::vector<Sample> samples);

  // Interpolated orientation at `t`; clamped to the first/last sample outside
  // the recorded range.
  [[nodiscard]] Orientation at(double t) const;
  [[nodiscard]] const std::vector<Sample>& samples() const noexcept { return samples_; }

 private:
  std::vector<Sample> samples_;  // sorted by t, non-empty
};

}  // namespace monocle

#endif
