// One meaning for an agent's answer (docs/ontology.md, section 'danger'):
// "obstacle" is "nearer than danger.distance_m along the path, or reached
// sooner than danger.ttc_s". The host applies it to every fresh result that
// carries a distance or a TTC, so a shipped agent and a third-party one mean
// the same thing; a result with neither keeps the agent's own flag.
#ifndef MONOCLE_AGENT_DANGER_RULE_HPP
#define MONOCLE_AGENT_DANGER_RULE_HPP

#include <monocle/agent_abi.h>

namespace monocle {

// Whether `result` states a distance or a TTC the rule can judge.
[[nodiscard]] bool has_measure(const monocle_result& result) noexcept;

// The rule on `result`'s distance and TTC. danger.ttc_s == 0: no TTC rule.
[[nodiscard]] bool breaks_danger_rule(const monocle_danger& danger,
                                      const monocle_result& result) noexcept;

// [any thread] Sets result.obstacle from the rule when the result carries a
// measure; otherwise leaves it as the agent set it.
void apply_danger_rule(const monocle_danger& danger, monocle_result& result) noexcept;

}  // namespace monocle

#endif
