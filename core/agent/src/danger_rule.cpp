#include "monocle/agent/danger_rule.hpp"

#include <cmath>

namespace monocle {

bool has_measure(const monocle_result& result) noexcept {
  return (result.has_distance != 0 && !std::isnan(result.distance_m)) ||
         (result.has_ttc != 0 && !std::isnan(result.ttc_s));
}

bool breaks_danger_rule(const monocle_danger& danger, const monocle_result& result) noexcept {
  const bool near = result.has_distance != 0 && std::isfinite(result.distance_m) &&
                    result.distance_m < danger.distance_m;
  // A negative TTC is an object moving away (or behind): never "soon".
  const bool soon = danger.ttc_s > 0.0 && result.has_ttc != 0 && std::isfinite(result.ttc_s) &&
                    result.ttc_s >= 0.0 && result.ttc_s < danger.ttc_s;
  return near || soon;
}

void apply_danger_rule(const monocle_danger& danger, monocle_result& result) noexcept {
  if (has_measure(result)) result.obstacle = breaks_danger_rule(danger, result) ? 1 : 0;
}

}  // namespace monocle
