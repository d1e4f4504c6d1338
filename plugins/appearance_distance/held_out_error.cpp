#include "held_out_error.hpp"

#include <monocle/plugins/common/median.hpp>

#include <algorithm>
#include <cmath>

namespace monocle::agents::appearance_distance {

namespace {

std::optional<double> median_of(const std::deque<double>& values) {
  if (values.size() < kLeastChecks) return std::nullopt;
  std::vector<double> sorted(values.begin(), values.end());
  return plugins::common::median_of(sorted);
}

}  // namespace

void HeldOutError::add(double predicted_m, double taught_m, double nearest) {
  if (!(taught_m > 0.0) || !std::isfinite(predicted_m) || !std::isfinite(nearest)) return;
  errors_.push_back(std::fabs(predicted_m - taught_m) / taught_m);
  nearest_.push_back(nearest);
  while (errors_.size() > window_) {
    errors_.pop_front();
    nearest_.pop_front();
  }
}

std::optional<double> HeldOutError::median() const {
  return median_of(errors_);
}

std::optional<double> HeldOutError::median_nearest() const {
  return median_of(nearest_);
}

void HeldOutError::restore(const std::vector<double>& errors, const std::vector<double>& nearest) {
  const size_t count = std::min(errors.size(), nearest.size());
  errors_.assign(errors.begin(), errors.begin() + static_cast<std::ptrdiff_t>(count));
  nearest_.assign(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(count));
  while (errors_.size() > window_) {
    errors_.pop_front();
    nearest_.pop_front();
  }
}

double familiarity(double nearest, double typical_nearest) {
  if (!(nearest > typical_nearest)) return 1.0;  // also a NaN nearest: no evidence against
  return std::clamp(typical_nearest / nearest, 0.0, 1.0);
}

double confidence_of_error(double median_relative_error, double most_sure, double zero_at) {
  return most_sure * std::clamp(1.0 - median_relative_error / zero_at, 0.0, 1.0);
}

}  // namespace monocle::agents::appearance_distance
