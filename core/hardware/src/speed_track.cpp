// Odometry sidecar CSV (t,speed_mps) and linear interpolation between samples.
#include "monocle/hardware/speed_track.hpp"

#include "time_series_csv.hpp"

#include <array>
#include <stdexcept>

namespace monocle {
namespace {

// Faster than any ground robot, drone or car this is meant for: a larger
// value is a unit mistake (km/h, mm/s).
constexpr double kMaxSpeed = 100.0;

constexpr std::array<time_series_csv::Column, 1> kOdometryColumns{{
    {"speed_mps", -kMaxSpeed, kMaxSpeed,
     " (metres per second forward, negative when reversing); is it in m/s?"},
}};
constexpr time_series_csv::Format kOdometryFormat{
    "odometry", "--odometry", "t (seconds from the first frame) and speed_mps", kOdometryColumns};

SpeedTrack speed_from_rows(const std::vector<time_series_csv::Row>& rows) {
  std::vector<SpeedTrack::Sample> samples;
  samples.reserve(rows.size());
  for (const time_series_csv::Row& row : rows) samples.push_back({row.t, row.values[0]});
  return SpeedTrack(std::move(samples));
}

}  // namespace

SpeedTrack SpeedTrack::load(const std::filesystem::path& file) {
  return speed_from_rows(time_series_csv::read(file, kOdometryFormat));
}

SpeedTrack SpeedTrack::parse(std::string_view text, const std::filesystem::path& file) {
  return speed_from_rows(time_series_csv::parse(text, file, kOdometryFormat));
}

SpeedTrack::SpeedTrack(std::vector<Sample> samples) : samples_(std::move(samples)) {
  if (samples_.empty()) throw std::invalid_argument("SpeedTrack needs at least one sample");
  const bool sorted = std::is_sorted(samples_.begin(), samples_.end(),
                                     [](const Sample& a, const Sample& b) { return a.t < b.t; });
  if (!sorted) throw std::invalid_argument("SpeedTrack samples must be sorted by t");
}

double SpeedTrack::at(double t) const {
  return time_series_csv::interpolate(samples_, t, &Sample::speed_mps,
                                      [](double before, double after, double fraction) {
                                        return before + (after - before) * fraction;
                                      });
}

}  // namespace monocle
