// The platform's forward speed over time from an odometry sidecar CSV
// (t,speed_mps), linearly interpolated to each frame's timestamp. With a
// speed, a time to contact becomes a distance and back.
#ifndef MONOCLE_HARDWARE_SPEED_TRACK_HPP
#define MONOCLE_HARDWARE_SPEED_TRACK_HPP

#include <filesystem>
#include <string_view>
#include <vector>

namespace monocle {

class SpeedTrack {
 public:
  struct Sample {
    double t = 0.0;
    double speed_mps = 0.0;
  };

  // Reads and validates the CSV. Throws InputError naming file:line and the
  // problem (bad header, non-numeric value, time going backwards, ...).
  static SpeedTrack load(const std::filesystem::path& file);
  // Same, from the CSV's text; `file` names it in diagnostics.
  static SpeedTrack parse(std::string_view text, const std::filesystem::path& file);
  explicit SpeedTrack(std::vector<Sample> samples);

  // Interpolated speed at `t`; clamped to the first/last sample outside the
  // recorded range.
  [[nodiscard]] double at(double t) const;
  [[nodiscard]] const std::vector<Sample>& samples() const noexcept { return samples_; }

 private:
  std::vector<Sample> samples_;  // sorted by t, non-empty
};

}  // namespace monocle

#endif
