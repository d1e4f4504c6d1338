// The arbiters that pick one agent's answer: the agent with the highest
// score wins, and hysteresis keeps the current leader until a challenger
// beats it by a margin, so the choice does not flicker between two close
// agents. most_confident scores confidence x weight (the paper);
// calibrated scores the calibrated probability that the answer is right x
// weight, so an agent that is often wrong when it says 0.9 no longer wins
// with 0.9.
#ifndef MONOCLE_DECIDE_RANKING_ARBITER_HPP
#define MONOCLE_DECIDE_RANKING_ARBITER_HPP

#include "monocle/decide/answer_probability.hpp"
#include "monocle/decide/arbiter.hpp"

#include <optional>
#include <string>

namespace monocle {

class RankingArbiter : public Arbiter {
 public:
  // `calibration` empty: the score is the stated confidence (most_confident).
  RankingArbiter(double hysteresis, std::optional<ConfidenceCalibration> calibration,
                 ArbiterKind kind);

  Decision decide(uint64_t frame, const std::vector<AgentFrameReport>& reports) override;
  void undo_last() noexcept override { leader_.swap(leader_before_); }
  [[nodiscard]] ArbiterKind kind() const noexcept override { return kind_; }

 private:
  [[nodiscard]] double answer_value(const AgentFrameReport& report) const noexcept;

  double hysteresis_;
  AnswerProbability probability_;
  ArbiterKind kind_;
  std::optional<std::string> leader_;
  std::optional<std::string> leader_before_;  // leader_ before the last decide()
};

class MostConfidentArbiter final : public RankingArbiter {
 public:
  explicit MostConfidentArbiter(double hysteresis)
      : RankingArbiter(hysteresis, std::nullopt, ArbiterKind::most_confident) {}
};

class CalibratedArbiter final : public RankingArbiter {
 public:
  CalibratedArbiter(double hysteresis, ConfidenceCalibration calibration)
      : RankingArbiter(hysteresis, std::move(calibration), ArbiterKind::calibrated) {}
};

}  // namespace monocle

#endif
