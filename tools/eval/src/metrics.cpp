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

namespace {

// Every ratio and median of `m` from its counts and error lists.
void finish(DetectionMetrics& m, uint64_t decided_frames) {
  m.precision = ratio(m.true_positives, m.true_positives + m.false_positives);
  m.recall = ratio(m.true_positives, m.positives());
  m.false_alarm_rate = ratio(m.false_positives, m.negatives());
  m.f1.reset();
  if (m.precision && m.recall) {
    const double sum = *m.precision + *m.recall;
    m.f1 = sum > 0.0 ? 2.0 * *m.precision * *m.recall / sum : 0.0;
  } else if (m.positives() > 0) {
    m.f1 = 0.0;  // positives exist but nothing was reported: recall 0
  }
  m.unknown_share = ratio(m.unknown_frames, decided_frames);
  m.ttc_frames = m.ttc_relative_errors.size();
  m.ttc_median_relative_error.reset();
  if (!m.ttc_relative_errors.empty()) m.ttc_median_relative_error = median(m.ttc_relative_errors);
  m.distance_frames = m.distance_abs_errors_m.size();
  m.distance_median_abs_error_m.reset();
  m.distance_median_relative_error.reset();
  if (!m.distance_abs_errors_m.empty()) {
    m.distance_median_abs_error_m = median(m.distance_abs_errors_m);
    m.distance_median_relative_error = median(m.distance_relative_errors);
  }
}

}  // namespace

DetectionMetrics pool(const std::vector<const DetectionMetrics*>& clips) {
  DetectionMetrics pooled;
  uint64_t decided = 0;
  for (const DetectionMetrics* clip : clips) {
    pooled.true_positives += clip->true_positives;
    pooled.false_positives += clip->false_positives;
    pooled.true_negatives += clip->true_negatives;
    pooled.false_negatives += clip->false_negatives;
    pooled.unlabelled += clip->unlabelled;
    pooled.unknown_frames += clip->unknown_frames;
    decided += clip->positives() + clip->negatives() + clip->unlabelled;
    const auto append = [](std::vector<double>& to, const std::vector<double>& from) {
      to.insert(to.end(), from.begin(), from.end());
    };
    append(pooled.ttc_relative_errors, clip->ttc_relative_errors);
    append(pooled.distance_abs_errors_m, clip->distance_abs_errors_m);
    append(pooled.distance_relative_errors, clip->distance_relative_errors);
  }
  finish(pooled, decided);
  return pooled;
}

DetectionMetrics score_clip(const std::vector<FrameLabel>& labels,
                            const std::vector<FrameOutcome>& outcomes) {
  DetectionMetrics m;
  for (size_t i = 0; i < outcomes.size(); ++i) {
    const FrameOutcome& outcome = outcomes[i];
    if (!outcome.known) ++m.unknown_frames;
    if (i >= labels.size() || !labels[i].obstacle.has_value()) {
      ++m.unlabelled;
    } else if (*labels[i].obstacle) {
      ++(outcome.obstacle ? m.true_positives : m.false_negatives);
    } else {
      ++(outcome.obstacle ? m.false_positives : m.true_negatives);
    }
    if (i < labels.size() && labels[i].ttc_s.has_value() && std::isfinite(*labels[i].ttc_s) &&
        *labels[i].ttc_s > 0.0 && outcome.ttc_s.has_value() && std::isfinite(*outcome.ttc_s)) {
      m.ttc_relative_errors.push_back(std::abs(*outcome.ttc_s - *labels[i].ttc_s) /
                                      *labels[i].ttc_s);
    }
    if (i < labels.size() && labels[i].distance_m.has_value() &&
        std::isfinite(*labels[i].distance_m) && *labels[i].distance_m > 0.0 &&
        outcome.distance_m.has_value() && std::isfinite(*outcome.distance_m)) {
      const double error = std::abs(*outcome.distance_m - *labels[i].distance_m);
      m.distance_abs_errors_m.push_back(error);
      m.distance_relative_errors.push_back(error / *labels[i].distance_m);
    }
  }
  finish(m, outcomes.size());
  const bool few_false_alarms =
      !m.false_alarm_rate || *m.false_alarm_rate <= kDetectedMaxFalseAlarmRate;
  if (m.positives() > 0) {
    m.detected = *m.recall >= kDetectedMinRecall && few_false_alarms;
  } else if (m.negatives() > 0) {
    m.detected = few_false_alarms;
  }
  return m;
}

std::optional<double> relative_improvement(double system, double baseline) {
  if (baseline == 0.0) return std::nullopt;
  return (system - baseline) / baseline;
}

}  // namespace monocle
