// What an agent's answer is worth once calibrated: the probability that it is
// right, from the confidence calibration when the agent has an entry, else
// its confidence as stated.
#ifndef MONOCLE_DECIDE_ANSWER_PROBABILITY_HPP
#define MONOCLE_DECIDE_ANSWER_PROBABILITY_HPP

#include "monocle/agent/agent_report.hpp"
#include "monocle/ontology/confidence_calibration.hpp"

#include <optional>
#include <vector>

namespace monocle {

class AnswerProbability {
 public:
  explicit AnswerProbability(std::optional<ConfidenceCalibration> calibration)
      : calibration_(std::move(calibration)) {}

  // [host-main] The probability that `report`'s obstacle answer is right, or
  // empty when no calibration entry applies to its agent.
  [[nodiscard]] std::optional<double> calibrated(const AgentFrameReport& report) const noexcept;
  // The calibrated probability, or the stated confidence when there is none.
  [[nodiscard]] double of(const AgentFrameReport& report) const noexcept;
  // The fused arbiter's log-odds weight for the agent (1 without an entry).
  [[nodiscard]] double fused_weight(const AgentFrameReport& report) const noexcept;
  [[nodiscard]] double fused_bias() const noexcept;
  // The agent's measured median relative distance (TTC) error; +infinity
  // when unmeasured, so a measured agent is preferred.
  [[nodiscard]] double distance_error(const AgentFrameReport& report) const noexcept;
  [[nodiscard]] double ttc_error(const AgentFrameReport& report) const noexcept;

 private:
  std::optional<ConfidenceCalibration> calibration_;
};

}  // namespace monocle

#endif
