#include "contact_track.hpp"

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
  double mean_t = 0.0;
  double mean_d = 0.0;
  for (const Sample& s : samples_) {
    mean_t += s.time_s;
    mean_d += s.distance_m;
  }
  const auto n = static_cast<double>(samples_.size());
  mean_t /= n;
  mean_d /= n;
  double covariance = 0.0;
  double variance = 0.0;
  for (const Sample& s : samples_) {
    covariance += (s.time_s - mean_t) * (s.distance_m - mean_d);
    variance += (s.time_s - mean_t) * (s.time_s - mean_t);
  }
  const double slope = variance > 0.0 ? covariance / variance : 0.0;
  return Line{mean_d + slope * (samples_.back().time_s - mean_t), slope};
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
