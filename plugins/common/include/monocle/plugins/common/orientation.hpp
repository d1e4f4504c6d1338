// Camera orientation and the small curves the surface agents turn evidence
// into confidence with (each agent documents its formula in docs/).
#ifndef MONOCLE_PLUGINS_COMMON_ORIENTATION_HPP
#define MONOCLE_PLUGINS_COMMON_ORIENTATION_HPP

#include <monocle/agent_abi.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace monocle::plugins::common {

// Degrees the optical axis points below level (0 = level, 90 = straight
// down, negative = looking up), or nullopt when the host does not know.
[[nodiscard]] inline std::optional<double> downward_pitch_deg(const monocle_frame& frame) {
  if (frame.orientation_known == 0 || !std::isfinite(frame.pitch_deg)) return std::nullopt;
  return -static_cast<double>(frame.pitch_deg);
}

// 0 at or below `low`, 1 at or above `high`, linear in between.
[[nodiscard]] inline double linear_ramp(double x, double low, double high) {
  if (high <= low) return x >= high ? 1.0 : 0.0;
  return std::clamp((x - low) / (high - low), 0.0, 1.0);
}

[[nodiscard]] inline double logistic(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

}  // namespace monocle::plugins::common

#endif
