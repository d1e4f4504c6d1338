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

class Arbiter {
 public:
  explicit Arbiter(double hysteresis) noexcept : hysteresis_(hysteresis) {}

  // [host-main] Decides frame `frame` from `reports`. Agents without a
  // result, or quarantined, do not take part.
  Decision decide(uint64_t frame, const std::vector<AgentFrameReport>& reports);

 private:
  double hysteresis_;
  std::optional<std::string> leader_;
};

}  // namespace monocle

#endif
