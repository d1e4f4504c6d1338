#include "monocle/ontology/confidence_calibration.hpp"

#include <algorithm>
#include <cmath>

namespace monocle {
namespace {

double clamp_probability(double probability) noexcept {
  if (!std::isfinite(probability)) return 0.5;
  return std::clamp(probability, kLeastProbability, 1.0 - kLeastProbability);
}

// The confidence's log-odds, kept finite at 0 and 1.
double logit_of(double confidence) noexcept {
  const double c = std::clamp(confidence, 1e-4, 1.0 - 1e-4);
  return std::log(c / (1.0 - c));
}

double isotonic_at(const std::vector<double>& xs, const std::vector<double>& ys,
                   double confidence) noexcept {
  if (xs.empty() || xs.size() != ys.size()) return 0.5;
  if (confidence <= xs.front()) return ys.front();
  if (confidence >= xs.back()) return ys.back();
  const auto upper = std::upper_bound(xs.begin(), xs.end(), confidence);
  const auto i = static_cast<size_t>(upper - xs.begin());
  const double span = xs[i] - xs[i - 1];
  if (span <= 0.0) return ys[i];
  const double share = (confidence - xs[i - 1]) / span;
  return ys[i - 1] + share * (ys[i] - ys[i - 1]);
}

}  // namespace

double ConfidenceMap::probability(double confidence) const noexcept {
  if (!std::isfinite(confidence)) return 0.5;
  const double c = std::clamp(confidence, 0.0, 1.0);
  if (method == CalibrationMethod::isotonic) {
    return clamp_probability(isotonic_at(knot_confidence, knot_probability, c));
  }
  return clamp_probability(1.0 / (1.0 + std::exp(-(a * logit_of(c) + b))));
}

double AgentCalibration::probability_right(bool obstacle, double confidence) const noexcept {
  const std::optional<ConfidenceMap>& by_answer = obstacle ? obstacle_answer : clear_answer;
  if (by_answer.has_value()) return by_answer->probability(confidence);
  if (any_answer.has_value()) return any_answer->probability(confidence);
  return clamp_probability(confidence);
}

const AgentCalibration* ConfidenceCalibration::find(std::string_view agent_id) const noexcept {
  const auto it = std::find_if(agents.begin(), agents.end(), [&](const AgentCalibration& agent) {
    return agent.agent_id == agent_id;
  });
  return it == agents.end() ? nullptr : &*it;
}

}  // namespace monocle
