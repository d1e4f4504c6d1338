#include "monocle/decide/measure_age.hpp"

#include <algorithm>
#include <cmath>

namespace monocle {

std::optional<double> closing_speed_of(const monocle_result& result) noexcept {
  if (result.has_distance == 0 || result.has_ttc == 0) return std::nullopt;
  const double distance = result.distance_m;
  const double ttc = result.ttc_s;
  if (!std::isfinite(distance) || !std::isfinite(ttc) || !(distance > 0.0) || !(ttc > 0.0)) {
    return std::nullopt;
  }
  return distance / ttc;
}

void bring_measures_to(Decision& decision, double now_s, std::optional<double> speed_mps) noexcept {
  if (decision.ttc_s.has_value() && *decision.ttc_s >= 0.0) {
    const double passed_s = now_s - decision.ttc_measured_t;
    if (passed_s > 0.0) decision.ttc_s = std::max(0.0, *decision.ttc_s - passed_s);
  }
  if (decision.distance_m.has_value()) {
    const double passed_s = now_s - decision.distance_measured_t;
    // A known speed wins over the result's own estimate, stopped or reversing
    // included: then nothing is closing.
    const std::optional<double> closing = speed_mps.has_value() && std::isfinite(*speed_mps)
                                              ? std::optional<double>(std::max(0.0, *speed_mps))
                                              : decision.distance_closing_mps;
    if (passed_s > 0.0 && closing.has_value() && *closing > 0.0) {
      decision.distance_m = std::max(0.0, *decision.distance_m - *closing * passed_s);
    }
  }
}

}  // namespace monocle
