#include "monocle/decide/answer_probability.hpp"

#include <algorithm>
#include <limits>

namespace monocle {

std::optional<double> AnswerProbability::calibrated(const AgentFrameReport& report) const noexcept {
  if (!calibration_.has_value() || !report.has_result) return std::nullopt;
  const AgentCalibration* entry = calibration_->find(report.agent_id);
  if (entry == nullptr) return std::nullopt;
  return entry->probability_right(report.result.obstacle != 0, report.confidence());
}

double AnswerProbability::of(const AgentFrameReport& report) const noexcept {
  return calibrated(report).value_or(std::clamp(static_cast<double>(report.confidence()),
                                                kLeastProbability, 1.0 - kLeastProbability));
}

double AnswerProbability::fused_weight(const AgentFrameReport& report) const noexcept {
  if (!calibration_.has_value()) return 1.0;
  const AgentCalibration* entry = calibration_->find(report.agent_id);
  return entry == nullptr ? 1.0 : entry->fused_weight;
}

double AnswerProbability::distance_error(const AgentFrameReport& report) const noexcept {
  const AgentCalibration* entry =
      calibration_.has_value() ? calibration_->find(report.agent_id) : nullptr;
  return entry != nullptr && entry->distance_error ? *entry->distance_error
                                                   : std::numeric_limits<double>::infinity();
}

double AnswerProbability::ttc_error(const AgentFrameReport& report) const noexcept {
  const AgentCalibration* entry =
      calibration_.has_value() ? calibration_->find(report.agent_id) : nullptr;
  return entry != nullptr && entry->ttc_error ? *entry->ttc_error
                                              : std::numeric_limits<double>::infinity();
}

double AnswerProbability::fused_bias() const noexcept {
  return calibration_.has_value() ? calibration_->fused_bias : 0.0;
}

}  // namespace monocle
