#include "contact_track.hpp"

#include <monocle/plugins/common/theil_sen.hpp>

#include <algorithm>
#include <cmath>

namespace monocle::agents::floor_detection {

namespace {

// A speed needs a few samples over some time: the distance is quantised by
// the cell rows, so two close samples say little.
constexpr size_t kMinSamples = 4;
constexpr double kMinSpan = 0.3;  // share of the window

}  // namespace

ContactTrack::ContactTrack(double window_s, double max_jump)
    : window_s_(window_s), max_jump_(max_jump) {}

void ContactTrack::add(double time_s, double distance_m) {
  if (!std::isfinite(distance_m)) {
    samples_.clear();
    return;
  }
  if (!samples_.empty() && time_s < samples_.back().time_s) samples_.clear();
  if (const auto expected = carried_to(time_s); expected.has_value()) {
    if (std::fabs(distance_m - *expected) > max_jump_ * std::max(*expected, distance_m)) {
      samples_.clear();
    }
  }
  samples_.push_back({time_s, distance_m});
  while (!samples_.empty() && samples_.front().time_s < time_s - window_s_) samples_.pop_front();
}

std::optional<ContactTrack::Line> ContactTrack::fit() const {
  if (samples_.empty()) return std::nullopt;
  const double span = samples_.back().time_s - samples_.front().time_s;
  if (samples_.size() < kMinSamples || span < kMinSpan * window_s_) {
    return Line{samples_.back().distance_m, 0.0};
  }
  // Theil-Sen (theil_sen.hpp), not least squares: one misread distance the
  // jump test let through (a far reading between near ones) pulled a
  // least-squares line far; on the tune side it made closing speeds of 7 m/s
  // out of 1, and most of the agent's TTC-only obstacles were wrong.
  const auto time_of = [](const Sample& sample) { return sample.time_s; };
  const auto distance_of = [](const Sample& sample) { return sample.distance_m; };
  const std::optional<double> slope =
      plugins::common::theil_sen_slope(samples_, time_of, distance_of, scratch_);
  if (!slope.has_value()) return Line{samples_.back().distance_m, 0.0};
  const double last_t = samples_.back().time_s;
  return Line{
      plugins::common::theil_sen_value_at(samples_, *slope, last_t, time_of, distance_of, scratch_),
      *slope};
}

std::optional<double> ContactTrack::closing_speed() const {
  const double span = samples_.empty() ? 0.0 : samples_.back().time_s - samples_.front().time_s;
  if (samples_.size() < kMinSamples || span < kMinSpan * window_s_) return std::nullopt;
  const auto line = fit();
  if (!line.has_value()) return std::nullopt;
  return -line->slope;
}

std::optional<double> ContactTrack::carried_to(double time_s) const {
  const auto line = fit();
  if (!line.has_value()) return std::nullopt;
  return std::max(0.0, line->at_last + line->slope * (time_s - samples_.back().time_s));
}

}  // namespace monocle::agents::floor_detection
