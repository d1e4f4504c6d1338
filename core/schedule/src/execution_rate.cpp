#include "monocle/schedule/execution_rate.hpp"

#include <algorithm>
#include <cmath>

namespace monocle {
namespace {

double clamp_confidence(double confidence) noexcept {
  if (!(confidence >= 0.0)) return 0.0;  // also catches NaN
  return std::min(confidence, 1.0);
}

double ideal_period(double confidence, int min_period, int max_period) noexcept {
  const double c = clamp_confidence(confidence);
  return static_cast<double>(max_period) - c * static_cast<double>(max_period - min_period);
}

}  // namespace

int period_for_confidence(double confidence, int min_period, int max_period) noexcept {
  const int low = std::max(1, std::min(min_period, max_period));
  const int high = std::max(low, max_period);
  const double ideal = ideal_period(confidence, low, high);
  return std::clamp(static_cast<int>(std::lround(ideal)), low, high);
}

ExecutionRate::ExecutionRate(int min_period, int max_period, ExecutionRateTuning tuning) noexcept
    : min_period_(std::max(1, std::min(min_period, max_period))),
      max_period_(std::max(min_period_, max_period)),
      tuning_(tuning),
      period_(max_period_) {
  tuning_.smoothing = std::clamp(tuning_.smoothing, 0.01, 1.0);
  tuning_.hysteresis_frames = std::clamp(tuning_.hysteresis_frames, 0.0, 0.49);
}

bool ExecutionRate::observe(float confidence) noexcept {
  const double c = clamp_confidence(static_cast<double>(confidence));
  // The first judgement starts the average: no reason to assume a prior.
  smoothed_ = seen_any_ ? smoothed_ + tuning_.smoothing * (c - smoothed_) : c;
  seen_any_ = true;

  const double ideal = ideal_period(smoothed_, min_period_, max_period_);
  if (std::abs(ideal - static_cast<double>(period_)) > 0.5 + tuning_.hysteresis_frames) {
    period_ = std::clamp(static_cast<int>(std::lround(ideal)), min_period_, max_period_);
  }
  ++frames_since_run_;
  return !ever_ran_ || frames_since_run_ >= period_;
}

void ExecutionRate::ran() noexcept {
  ever_ran_ = true;
  frames_since_run_ = 0;
}

}  // namespace monocle
