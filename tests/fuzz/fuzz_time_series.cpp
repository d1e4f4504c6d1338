// libFuzzer harness: the timed sidecar CSVs, IMU (t,pitch_deg,roll_deg) and
// odometry (t,speed_mps), which share one parser (time_series_csv); each
// input goes to both, and what parses is interpolated where a run would
// look it up (before, at and between the samples, and at NaN).
// Seeds: tests/fuzz/corpus/time_series.
#include "fuzz_support.hpp"
#include "monocle/hardware/orientation_track.hpp"
#include "monocle/hardware/speed_track.hpp"

#include <cmath>
#include <limits>

namespace {

template <typename Track>
void look_up(const Track& track) {
  const double first = track.samples().front().t;
  const double last = track.samples().back().t;
  for (const double t : {first - 1.0, first, (first + last) / 2.0, last, last + 1.0,
                         std::numeric_limits<double>::quiet_NaN()}) {
    (void)track.at(t);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  monocle::fuzz::parse_one(data, size, [](const std::string& text) {
    look_up(monocle::OrientationTrack::parse(text, "fuzz/imu.csv"));
  });
  return monocle::fuzz::parse_one(data, size, [](const std::string& text) {
    look_up(monocle::SpeedTrack::parse(text, "fuzz/odometry.csv"));
  });
}
