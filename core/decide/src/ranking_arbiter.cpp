#include "monocle/decide/ranking_arbiter.hpp"

#include "monocle/decide/measure_age.hpp"

#include <cmath>

namespace monocle {

RankingArbiter::RankingArbiter(double hysteresis, std::optional<ConfidenceCalibration> calibration,
                               ArbiterKind kind)
    : hysteresis_(hysteresis), probability_(std::move(calibration)), kind_(kind) {}

double RankingArbiter::answer_value(const AgentFrameReport& report) const noexcept {
  if (kind_ == ArbiterKind::most_confident) return report.confidence();
  return probability_.of(report);
}

Decision RankingArbiter::decide(uint64_t frame, const std::vector<AgentFrameReport>& reports) {
  const AgentFrameReport* best = nullptr;
  const AgentFrameReport* second = nullptr;
  const AgentFrameReport* current_leader = nullptr;
  const auto score_of = [this](const AgentFrameReport& report) {
    return answer_value(report) * report.weight;
  };
  leader_before_ = leader_;
  Decision decision;
  decision.arbiter = arbiter_name(kind_);
  if (kind_ != ArbiterKind::most_confident) {
    decision.probability_right.reserve(reports.size());
    for (const AgentFrameReport& report : reports) {
      decision.probability_right.push_back(probability_.calibrated(report));
    }
  }
  for (const AgentFrameReport& report : reports) {
    if (!takes_part(report)) continue;
    if (leader_.has_value() && report.agent_id == *leader_) current_leader = &report;
    if (best == nullptr || score_of(report) > score_of(*best)) {
      second = best;
      best = &report;
    } else if (second == nullptr || score_of(report) > score_of(*second)) {
      second = &report;
    }
  }
  if (best == nullptr) {
    leader_.reset();
    return decision;
  }
  const AgentFrameReport* chosen = best;
  const AgentFrameReport* other = second;
  if (current_leader != nullptr && current_leader != best &&
      score_of(*best) < score_of(*current_leader) + hysteresis_) {
    chosen = current_leader;
    other = best;
    decision.held_by_hysteresis = true;
  }
  leader_ = chosen->agent_id;
  decision.known = true;
  decision.agent = chosen->agent_id;
  decision.obstacle = chosen->result.obstacle != 0;
  decision.confidence = static_cast<float>(answer_value(*chosen));
  decision.score = score_of(*chosen);
  decision.result_age = chosen->age(frame);
  if (chosen->result.has_ttc != 0 && std::isfinite(chosen->result.ttc_s)) {
    decision.ttc_s = chosen->result.ttc_s;
    decision.ttc_measured_t = chosen->result_t;
  }
  if (chosen->result.has_distance != 0 && std::isfinite(chosen->result.distance_m)) {
    decision.distance_m = chosen->result.distance_m;
    decision.distance_measured_t = chosen->result_t;
    decision.distance_closing_mps = closing_speed_of(chosen->result);
  }
  if (other != nullptr) {
    decision.runner_up = other->agent_id;
    decision.runner_up_score = score_of(*other);
  }
  return decision;
}

}  // namespace monocle
