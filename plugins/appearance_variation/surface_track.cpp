#include "surface_track.hpp"

#include <monocle/plugins/common/theil_sen.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace monocle::agents::appearance_variation {

namespace {

// Slower than this the surface is not closing in (no TTC).
constexpr double kMinClosingSpeed = 0.05;
// A slope needs this many samples spanning this much time to mean anything.
constexpr size_t kMinSamples = 5;
constexpr double kMinSpan = 0.5;
// A foot seen again after being carried forward restarts the track when it
// is further than this share from where the dead reckoning put it.
constexpr double kReacquireTolerance = 0.25;
// A measured foot further than this share from an established track's line
// is an outlier; this many in a row mean the scene changed (restart).
constexpr double kGateTolerance = 0.3;
constexpr int kOutliersToRestart = 3;
// ln-size growth per second below which the surface is not growing.
constexpr double kMinGrowthRate = 0.02;

// Theil-Sen slope of value over time (theil_sen.hpp), or nullopt with too
// few samples. Robust where a least-squares line is not: the first samples
// of a surface coming into view during a turn change faster than the
// approach, and a few of them would tilt the whole line. `slopes` is
// scratch, reused.
template <typename Samples>
std::optional<double> slope_of(const Samples& samples, std::vector<double>& slopes) {
  if (samples.size() < kMinSamples || samples.back().first - samples.front().first < kMinSpan) {
    return std::nullopt;
  }
  return plugins::common::theil_sen_slope(
      samples, [](const auto& sample) { return sample.first; },
      [](const auto& sample) { return sample.second; }, slopes);
}

// The distance now (at the last sample's time) on the line of slope
// -speed through the samples: the median of each sample moved to now.
template <typename Samples>
double fitted_now(const Samples& samples, double speed, std::vector<double>& moved) {
  return plugins::common::theil_sen_value_at(
      samples, -speed, samples.back().first, [](const auto& sample) { return sample.first; },
      [](const auto& sample) { return sample.second; }, moved);
}

}  // namespace

SurfaceTrack::SurfaceTrack(double window_s, double carry_s)
    : window_s_(window_s), carry_s_(carry_s) {}

void SurfaceTrack::reset() {
  distances_.clear();
  moving_.clear();
  log_sizes_.clear();
  last_contact_.reset();
  last_speed_mps_ = 0.0;
  carrying_ = false;
  outliers_ = 0;
}

void SurfaceTrack::prune(double t_s) {
  // A time going backwards (a new run, a seek) drops everything.
  if ((!distances_.empty() && distances_.back().first > t_s) ||
      (!log_sizes_.empty() && log_sizes_.back().first > t_s) ||
      (last_contact_.has_value() && last_contact_->first > t_s)) {
    reset();
  }
  while (!distances_.empty() && distances_.front().first < t_s - window_s_) distances_.pop_front();
  while (!moving_.empty() && moving_.front().first < t_s - window_s_) moving_.pop_front();
  while (!log_sizes_.empty() && log_sizes_.front().first < t_s - window_s_) log_sizes_.pop_front();
}

SurfaceEstimate SurfaceTrack::observe(double t_s, const SurfaceObservation& observation) {
  prune(t_s);
  SurfaceEstimate estimate;
  if (observation.size_px.has_value() && *observation.size_px > 0.0) {
    log_sizes_.emplace_back(t_s, std::log(*observation.size_px));
  } else {
    log_sizes_.clear();
  }

  if (observation.contact_distance_m.has_value()) {
    const double distance = *observation.contact_distance_m;
    estimate.source = EstimateSource::kContact;
    estimate.distance_m = distance;
    if (!std::isfinite(distance)) {
      // At or above the horizon: far away, and no speed to learn from it.
      distances_.clear();
      moving_.clear();
      last_contact_.reset();
      return estimate;
    }
    if (carrying_ && last_contact_.has_value()) {
      // The foot is back after being carried forward: if it is not where
      // the dead reckoning put it, the motion changed (a stop, a turn), and
      // the old samples would only bend the new slope.
      const double predicted =
          last_contact_->second - std::max(last_speed_mps_, 0.0) * (t_s - last_contact_->first);
      if (std::fabs(distance - predicted) > kReacquireTolerance * std::max(predicted, 0.1)) {
        distances_.clear();
        moving_.clear();
      }
    }
    carrying_ = false;
    if (distances_.size() >= kMinSamples && last_contact_.has_value()) {
      // An established track gates single measurements: a foot far from the
      // line through the recent ones (a patch of floor merged into the
      // surface for a frame or two) is not taken until it persists.
      const double speed = std::max(last_speed_mps_, 0.0);
      const double predicted =
          std::max(last_contact_->second - speed * (t_s - last_contact_->first), 0.0);
      if (std::fabs(distance - predicted) > kGateTolerance * std::max(predicted, 0.1) &&
          ++outliers_ < kOutliersToRestart) {
        estimate.source = EstimateSource::kExtrapolated;
        estimate.distance_m = predicted;
        estimate.closing_speed_mps = speed;
        if (speed > kMinClosingSpeed) estimate.ttc_s = predicted / speed;
        return estimate;
      }
      if (outliers_ >= kOutliersToRestart) {
        distances_.clear();
        moving_.clear();
      }
      outliers_ = 0;
    }
    distances_.emplace_back(t_s, distance);
    const double moving = observation.moving_distance_m.value_or(distance);
    if (std::isfinite(moving)) moving_.emplace_back(t_s, moving);
    const std::optional<double> slope = slope_of(moving_, work_);
    last_speed_mps_ =
        observation.speed_mps >= 0.0 ? observation.speed_mps : (slope.has_value() ? -*slope : 0.0);
    // Carried forward from the line through the recent contacts, not from
    // the last one alone: the last foot seen sits on the image's bottom
    // rows, where it is measured worst.
    last_contact_ = std::make_pair(t_s, fitted_now(distances_, last_speed_mps_, work_));
    estimate.closing_speed_mps = last_speed_mps_;
    if (last_speed_mps_ > kMinClosingSpeed) estimate.ttc_s = distance / last_speed_mps_;
    return estimate;
  }

  if (last_contact_.has_value() && t_s - last_contact_->first <= carry_s_) {
    const double speed = observation.speed_mps >= 0.0 ? observation.speed_mps : last_speed_mps_;
    double distance = last_contact_->second - std::max(speed, 0.0) * (t_s - last_contact_->first);
    distance = std::max(distance, 0.0);
    estimate.source = EstimateSource::kExtrapolated;
    estimate.distance_m = distance;
    carrying_ = true;
    estimate.closing_speed_mps = speed;
    if (speed > kMinClosingSpeed) estimate.ttc_s = distance / speed;
    return estimate;
  }

  const std::optional<double> growth = slope_of(log_sizes_, work_);
  if (growth.has_value() && *growth > kMinGrowthRate) {
    estimate.source = EstimateSource::kGrowth;
    estimate.ttc_s = 1.0 / *growth;
  }
  return estimate;
}

}  // namespace monocle::agents::appearance_variation
