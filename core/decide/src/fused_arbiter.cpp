#include "monocle/decide/fused_arbiter.hpp"

#include "monocle/decide/measure_age.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace monocle {
namespace {

double logit(double p) noexcept {
  return std::log(p / (1.0 - p));
}

// The agents that agree with `obstacle`, strongest pull first.
std::vector<size_t> agreeing_by_strength(const std::vector<AgentContribution>& contributions,
                                         bool obstacle) {
  std::vector<size_t> order;
  for (size_t i = 0; i < contributions.size(); ++i) {
    if ((contributions[i].log_odds > 0.0) == obstacle) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return std::fabs(contributions[a].log_odds) > std::fabs(contributions[b].log_odds);
  });
  return order;
}

}  // namespace

FusedArbiter::FusedArbiter(double hysteresis, std::optional<ConfidenceCalibration> calibration)
    : hysteresis_(hysteresis), probability_(std::move(calibration)) {}

Decision FusedArbiter::decide(uint64_t frame, const std::vector<AgentFrameReport>& reports) {
  last_answer_before_ = last_answer_;
  Decision decision;
  decision.arbiter = arbiter_name(ArbiterKind::fused);
  decision.probability_right.reserve(reports.size());
  std::vector<const AgentFrameReport*> taking_part;
  double log_odds = probability_.fused_bias();
  for (const AgentFrameReport& report : reports) {
    decision.probability_right.push_back(probability_.calibrated(report));
    if (!takes_part(report)) continue;
    const double right = probability_.of(report);
    const double obstacle = report.result.obstacle != 0 ? right : 1.0 - right;
    const double pull = probability_.fused_weight(report) * report.weight * logit(obstacle);
    decision.contributions.push_back(AgentContribution{report.agent_id, pull});
    taking_part.push_back(&report);
    log_odds += pull;
  }
  if (taking_part.empty()) {
    last_answer_.reset();
    return decision;
  }
  const double p_obstacle = 1.0 / (1.0 + std::exp(-log_odds));
  bool obstacle = p_obstacle >= 0.5;
  if (last_answer_.has_value() && obstacle != *last_answer_ &&
      std::fabs(p_obstacle - 0.5) < hysteresis_ / 2.0) {
    obstacle = *last_answer_;
    decision.held_by_hysteresis = true;
  }
  last_answer_ = obstacle;
  decision.known = true;
  decision.obstacle = obstacle;
  decision.obstacle_probability = p_obstacle;
  decision.confidence = static_cast<float>(obstacle ? p_obstacle : 1.0 - p_obstacle);
  decision.score = decision.confidence;

  // Named after the strongest agent in favour (or, when only the bias is,
  // the one that pulls least against); it gives the distance and TTC, or
  // the next agent in favour that has them.
  std::vector<size_t> in_favour = agreeing_by_strength(decision.contributions, obstacle);
  if (in_favour.empty()) {
    std::vector<size_t> against = agreeing_by_strength(decision.contributions, !obstacle);
    in_favour.push_back(against.back());
  }
  const AgentFrameReport& named = *taking_part[in_favour.front()];
  decision.agent = named.agent_id;
  decision.result_age = named.age(frame);
  if (in_favour.size() > 1) {
    const AgentContribution& next = decision.contributions[in_favour[1]];
    decision.runner_up = next.agent;
    decision.runner_up_score = std::fabs(next.log_odds);
  }
  // The distance and TTC of the agent in favour that measures them best
  // (calibrate-confidence's median errors), the strongest first on a tie.
  double best_distance_error = std::numeric_limits<double>::infinity();
  double best_ttc_error = std::numeric_limits<double>::infinity();
  for (const size_t index : in_favour) {
    const AgentFrameReport& report = *taking_part[index];
    const monocle_result& result = report.result;
    const double distance_error = probability_.distance_error(report);
    if (result.has_distance != 0 && std::isfinite(result.distance_m) &&
        (!decision.distance_m || distance_error < best_distance_error)) {
      decision.distance_m = result.distance_m;
      decision.distance_measured_t = report.result_t;
      decision.distance_closing_mps = closing_speed_of(result);
      best_distance_error = distance_error;
    }
    const double ttc_error = probability_.ttc_error(report);
    if (result.has_ttc != 0 && std::isfinite(result.ttc_s) &&
        (!decision.ttc_s || ttc_error < best_ttc_error)) {
      decision.ttc_s = result.ttc_s;
      decision.ttc_measured_t = report.result_t;
      best_ttc_error = ttc_error;
    }
  }
  return decision;
}

}  // namespace monocle
