// Scores a run's per-frame decisions against a clip's labels. Definitions are
// in docs/evaluation.md; every ratio is empty when its denominator is zero.
#ifndef MONOCLE_EVAL_METRICS_HPP
#define MONOCLE_EVAL_METRICS_HPP

#include "monocle/eval/labels.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace monocle {

// The paper's per-scenario success: the obstacle is reported on most of its
// frames and on few of the others.
inline constexpr double kDetectedMinRecall = 0.5;
inline constexpr double kDetectedMaxFalseAlarmRate = 0.2;

struct FrameOutcome {
  bool known = true;  // false: the decision was "unknown" (scored as clear)
  bool obstacle = false;
  std::optional<double> ttc_s;       // finite TTC of the decision, if any
  std::optional<double> distance_m;  // the decision's distance, if any
};

struct DetectionMetrics {
  uint64_t true_positives = 0;
  uint64_t false_positives = 0;
  uint64_t true_negatives = 0;
  uint64_t false_negatives = 0;
  uint64_t unlabelled = 0;                 // decisions on frames without an obstacle label
  std::optional<double> precision;         // TP / (TP + FP)
  std::optional<double> recall;            // TP / (TP + FN)
  std::optional<double> f1;                // 2PR / (P + R); 0 when P = R = 0
  std::optional<double> false_alarm_rate;  // FP / (FP + TN)
  std::optional<bool> detected;            // empty when no frame is labelled
  uint64_t ttc_frames = 0;                 // frames with a finite labelled TTC and a decision TTC
  std::optional<double> ttc_median_relative_error;  // median |ttc - truth| / truth
  uint64_t unknown_frames = 0;          // decisions that were "unknown" (scored as clear)
  std::optional<double> unknown_share;  // unknown_frames / frames decided
  uint64_t distance_frames = 0;  // frames with a finite labelled distance and a decision distance
  std::optional<double> distance_median_abs_error_m;     // median |d - truth|
  std::optional<double> distance_median_relative_error;  // median |d - truth| / truth
  // The per-frame errors behind the medians, for pooling over clips.
  std::vector<double> ttc_relative_errors;
  std::vector<double> distance_abs_errors_m;
  std::vector<double> distance_relative_errors;

  [[nodiscard]] uint64_t positives() const noexcept { return true_positives + false_negatives; }
  [[nodiscard]] uint64_t negatives() const noexcept { return false_positives + true_negatives; }
};

// Frame i of `outcomes` is compared with labels[i]; frames past the labels
// count as unlabelled.
DetectionMetrics score_clip(const std::vector<FrameLabel>& labels,
                            const std::vector<FrameOutcome>& outcomes);

// The counts and errors of several clips pooled, every ratio and median
// recomputed from them (`detected` stays empty: it is a per-clip verdict).
DetectionMetrics pool(const std::vector<const DetectionMetrics*>& clips);

// (system - baseline) / baseline: the paper's "66.6 % better" with successes
// counted per scenario. Empty when the baseline is zero.
std::optional<double> relative_improvement(double system, double baseline);

double median(std::vector<double> values);  // 0 for an empty list

}  // namespace monocle

#endif
