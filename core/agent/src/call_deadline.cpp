#include "monocle/agent/call_deadline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace monocle {

std::chrono::milliseconds CallDeadline::deadline(std::optional<double> period_s) const noexcept {
  if (slowest_ms_ < 0.0) return kCeiling;
  double ms = kCostsPerDeadline * slowest_ms_;
  if (period_s.has_value() && std::isfinite(*period_s)) {
    ms = std::max(ms, kPeriodsPerDeadline * *period_s * 1e3);
  }
  const auto chosen = std::chrono::milliseconds(static_cast<int64_t>(std::ceil(std::min(ms, 1e9))));
  return std::clamp(chosen, floor_, std::max(floor_, kCeiling));
}

void CallDeadline::record(double wall_ms) noexcept {
  if (warm_) {
    slowest_ms_ = std::max(slowest_ms_, wall_ms);
  } else {
    slowest_ms_ = std::max(slowest_ms_, 0.0);
    warm_ = true;
  }
}

}  // namespace monocle
