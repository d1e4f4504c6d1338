// Chooses each frame's decision from the agents' results, by one of three
// policies named in the ontology (host.arbiter, docs/ontology.md):
//   most_confident  the paper's: the highest confidence x weight wins;
//   calibrated      the answer most likely right by the confidence
//                   calibration wins (ranking_arbiter.hpp);
//   fused           the agents' calibrated obstacle probabilities are
//                   combined in weighted log-odds (fused_arbiter.hpp).
#ifndef MONOCLE_DECIDE_ARBITER_HPP
#define MONOCLE_DECIDE_ARBITER_HPP

#include "monocle/decide/decision.hpp"
#include "monocle/ontology/ontology.hpp"

#include <memory>
#include <vector>

namespace monocle {

// An answer below this confidence is the agent saying "I cannot tell yet"
// (optical flow on its first frame, floor detection without a floor in
// view): it takes no part, so it never wins a decision by default. With no
// answer at or above it the decision is "unknown".
inline constexpr float kLeastEstimateConfidence = 0.05F;

// Whether `report` takes part in this frame's decision: it has a result, is
// not quarantined and its confidence is at least kLeastEstimateConfidence.
[[nodiscard]] bool takes_part(const AgentFrameReport& report) noexcept;

// One per session; keeps what hysteresis needs between frames.
class Arbiter {
 public:
  Arbiter() = default;
  Arbiter(const Arbiter&) = delete;
  Arbiter& operator=(const Arbiter&) = delete;
  Arbiter(Arbiter&&) = delete;
  Arbiter& operator=(Arbiter&&) = delete;
  virtual ~Arbiter() = default;

  // [host-main] Decides frame `frame` from `reports` (one per active agent,
  // in ontology order). Without any report taking part the decision is
  // unknown (Decision::known false).
  virtual Decision decide(uint64_t frame, const std::vector<AgentFrameReport>& reports) = 0;
  // [host-main] At most once after each decide(): forgets what it kept for the next frame, so
  // the same frame can be decided again from the state before it: the
  // session does when it refreshed a carried result the decision rested on.
  virtual void undo_last() noexcept = 0;
  [[nodiscard]] virtual ArbiterKind kind() const noexcept = 0;
};

// The arbiter `host.arbiter` names. `calibration` (copied) is needed by the
// calibrated and fused arbiters; without it they take the confidences as
// stated (bind_calibration has warned).
std::unique_ptr<Arbiter> make_arbiter(const HostSettings& host,
                                      const std::optional<ConfidenceCalibration>& calibration);

}  // namespace monocle

#endif
