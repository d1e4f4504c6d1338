// IMU sidecar CSV (t,pitch_deg,roll_deg) and linear interpolation between
// samples.
#include "monocle/hardware/orientation_track.hpp"

#include "time_series_csv.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace monocle {
namespace {

constexpr std::array<time_series_csv::Column, 2> kImuColumns{{
    {"pitch_deg", -90.0, 90.0, " (0 = level, -90 = straight down); is it in degrees?"},
    {"roll_deg", -180.0, 180.0, "; is it in degrees?"},
}};
constexpr time_series_csv::Format kImuFormat{
    "IMU", "--imu", "t (seconds from the first frame), pitch_deg and roll_deg", kImuColumns};

OrientationTrack orientation_from_rows(const std::vector<time_series_csv::Row>& rows) {
  std::vector<OrientationTrack::Sample> samples;
  samples.reserve(rows.size());
  for (const time_series_csv::Row& row : rows) {
    samples.push_back(
        {row.t, Orientation{static_cast<float>(row.values[0]), static_cast<float>(row.values[1])}});
  }
  return OrientationTrack(std::move(samples));
}

}  // namespace

OrientationTrack OrientationTrack::load(const std::filesystem::path& file) {
  return orientation_from_rows(time_series_csv::read(file, kImuFormat));
}

OrientationTrack OrientationTrack::parse(std::string_view text, const std::filesystem::path& file) {
  return orientation_from_rows(time_series_csv::parse(text, file, kImuFormat));
}

OrientationTrack::OrientationTrack(std::vector<Sample> samples) : samples_(std::move(samples)) {
  if (samples_.empty()) throw std::invalid_argument("OrientationTrack needs at least one sample");
  const bool sorted = std::is_sorted(samples_.begin(), samples_.end(),
                                     [](const Sample& a, const Sample& b) { return a.t < b.t; });
  if (!sorted) throw std::invalid_argument("OrientationTrack samples must be sorted by t");
}

Orientation OrientationTrack::at(double t) const {
  return time_series_csv::interpolate(
      samples_, t, &Sample::orientation,
      [](const Orientation& before, const Orientation& after, double fraction) {
        const auto lerp = [fraction](float a, float b) {
          return static_cast<float>(a + (static_cast<double>(b) - a) * fraction);
        };
        return Orientation{lerp(before.pitch_deg, after.pitch_deg),
                           lerp(before.roll_deg, after.roll_deg)};
      });
}

}  // namespace monocle
