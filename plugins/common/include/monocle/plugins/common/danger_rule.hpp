// The one meaning of `obstacle` (docs/ontology.md, section 'danger'): nearer
// than danger.distance_m along the path, or sooner than danger.ttc_s. Every
// shipped agent decides it with this function, and the host applies the
// same rule to whatever distance or TTC a result carries, so third-party
// agents mean the same too.
#ifndef MONOCLE_PLUGINS_COMMON_DANGER_RULE_HPP
#define MONOCLE_PLUGINS_COMMON_DANGER_RULE_HPP

#include <monocle/agent_abi.h>

#include <cmath>
#include <optional>

namespace monocle::plugins::common {

struct DangerRule {
  double distance_m = 1.0;
  double ttc_s = 2.0;  // 0: no TTC rule (only the distance counts)
};

// The frame's rule; the ontology's defaults from a revision-1 host.
[[nodiscard]] inline DangerRule danger_rule_of(const monocle_frame& frame) {
  if (frame.danger == nullptr) return {};
  return {frame.danger->distance_m, frame.danger->ttc_s};
}

[[nodiscard]] inline bool is_dangerous(const DangerRule& rule, std::optional<double> distance_m,
                                       std::optional<double> ttc_s) {
  const bool near =
      distance_m.has_value() && std::isfinite(*distance_m) && *distance_m < rule.distance_m;
  const bool soon = rule.ttc_s > 0.0 && ttc_s.has_value() && std::isfinite(*ttc_s) &&
                    *ttc_s >= 0.0 && *ttc_s < rule.ttc_s;
  return near || soon;
}

}  // namespace monocle::plugins::common

#endif
