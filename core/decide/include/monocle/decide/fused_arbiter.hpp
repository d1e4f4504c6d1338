// The fused arbiter: every agent that takes part pulls the decision towards
// its answer with the log-odds of its calibrated obstacle probability, times
// the weight `monocle calibrate-confidence` fitted for it (times its ontology
// weight); with the fitted bias the sum is the log-odds of an obstacle. Two
// half-sure agents that agree can so outvote one sure agent that is wrong,
// which no arbiter that picks one agent can do. Hysteresis holds the last
// answer while the probability stays within hysteresis / 2 of one half. The
// distance and TTC are those of the agent in favour whose measurements were
// nearest the labels when it was calibrated.
#ifndef MONOCLE_DECIDE_FUSED_ARBITER_HPP
#define MONOCLE_DECIDE_FUSED_ARBITER_HPP

#include "monocle/decide/answer_probability.hpp"
#include "monocle/decide/arbiter.hpp"

#include <optional>

namespace monocle {

class FusedArbiter final : public Arbiter {
 public:
  FusedArbiter(double hysteresis, std::optional<ConfidenceCalibration> calibration);

  Decision decide(uint64_t frame, const std::vector<AgentFrameReport>& reports) override;
  void undo_last() noexcept override { last_answer_ = last_answer_before_; }
  [[nodiscard]] ArbiterKind kind() const noexcept override { return ArbiterKind::fused; }

 private:
  double hysteresis_;
  AnswerProbability probability_;
  std::optional<bool> last_answer_;
  std::optional<bool> last_answer_before_;  // last_answer_ before the last decide()
};

}  // namespace monocle

#endif
