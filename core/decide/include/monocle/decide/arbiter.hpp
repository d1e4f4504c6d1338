// Chooses each frame's decision from the agents' results. The paper's policy,
// "most_confident": the agent with the highest confidence x weight wins.
// Hysteresis keeps the current leader until a challenger beats it by a
// margin, so the choice does not flicker between two close agents.
#ifndef MONOCLE_DECIDE_ARBITER_HPP
#define MONOCLE_DECIDE_ARBITER_HPP

#include "monocle/decide/decision.hpp"

#include <optional>
#include <string>
#include <vector>

namespace monocle {

// An answer below this confidence is the agent saying "I cannot tell yet"
// (optical flow on its first frame, floor detection without a floor in
// view): it takes no part, so it never wins a decision by default. With no
// answer at or above it the decision is "unknown".
inline constexpr float kLeastEstimateConfidence = 0.05F;

class Arbiter {
 public:
  explicit Arbiter(double hysteresis) noexcept : hysteresis_(hysteresis) {}

  // [host-main] Decides frame `frame` from `reports`. Agents without a
  // result, quarantined, or below kLeastEstimateConfidence do not take part;
  // without any the decision is unknown (Decision::known false).
  Decision decide(uint64_t frame, const std::vector<AgentFrameReport>& reports);

 private:
  double hysteresis_;
  std::optional<std::string> leader_;
};

}  // namespace monocle

#endif
