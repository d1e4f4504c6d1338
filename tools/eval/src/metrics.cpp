#include "monocle/eval/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace monocle {
namespace {

std::optional<double> ratio(uint64_t numerator, uint64_t denominator) {
  if (denominator == 0) return std::nullopt;
  return static_cast<double>(numerator) / static_cast<double>(denominator);
}

}  // namespace

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle),
                   values.end());
  const double upper = values[middle];
  if (values.size() % 2 == 1) return upper;
  const double lower =
      *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle));
  return 0.5 * (lower + upper);
}

DetectionMetrics score_clip(const std::vector<FrameLabel>& labels,
                            const std::vector<FrameOutcome>& outcomes) {
  DetectionMetrics m;
  std::vector<double> ttc_errors;
  for (size_t i = 0; i < outcomes.size(); ++i) {
    const FrameOutcome& outcome = outcomes[i];
    if (i >= labels.size() || !labels[i].obstacle.has_value()) {
      ++m.unlabelled;
    } else if (*labels[i].obstacle) {
      ++(outcome.obstacle ? m.true_positives : m.false_negatives);
    } else {
      ++(outcome.obstacle ? m.false_positives : m.true_negatives);
    }
    if (i < labels.size() && labels[i].ttc_s.has_value() && std::isfinite(*labels[i].ttc_s) &&
        *labels[i].ttc_s > 0.0 && outcome.ttc_s.has_value() && std::isfinite(*outcome.ttc_s)) {
      ttc_errors.push_back(std::abs(*outcome.ttc_s - *labels[i].ttc_s) / *labels[i].ttc_s);
    }
  }
  m.precision = ratio(m.true_positives, m.true_positives + m.false_positives);
  m.recall = ratio(m.true_positives, m.positives());
  m.false_alarm_rate = ratio(m.false_positives, m.negatives());
  if (m.precision && m.recall) {
    const double sum = *m.precision + *m.recall;
    m.f1 = sum > 0.0 ? 2.0 * *m.precision * *m.recall / sum : 0.0;
  } else if (m.positives() > 0) {
    m.f1 = 0.0;  // positives exist but nothing was reported: recall 0
  }
  const bool few_false_alarms =
      !m.false_alarm_rate || *m.false_alarm_rate <= kDetectedMaxFalseAlarmRate;
  if (m.positives() > 0) {
    m.detected = *m.recall >= kDetectedMinRecall && few_false_alarms;
  } else if (m.negatives() > 0) {
    m.detected = few_false_alarms;
  }
  m.ttc_frames = ttc_errors.size();
  if (!ttc_errors.empty()) m.ttc_median_relative_error = median(std::move(ttc_errors));
  return m;
}

std::optional<double> relative_improvement(double system, double baseline) {
  if (baseline == 0.0) return std::nullopt;
  return (system - baseline) / baseline;
}

}  // namespace monocle
