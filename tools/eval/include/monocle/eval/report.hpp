// The evaluation's results as JSON (for tools) and Markdown (for people).
#ifndef MONOCLE_EVAL_REPORT_HPP
#define MONOCLE_EVAL_REPORT_HPP

#include "monocle/eval/results.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace monocle {

// Scenario successes of one mode over the clips that have labels.
struct ModeTally {
  std::string mode;
  int detected = 0;
  int scored = 0;  // clips with a detected verdict for this mode
  uint64_t frames = 0;
  double cpu_ms = 0.0;  // process CPU over all clips
};

struct OverallSummary {
  std::vector<ModeTally> modes;
  std::optional<int> system_detected;  // adaptive
  std::optional<int> best_single_detected;
  std::optional<std::string> best_single_mode;
  std::optional<double> mean_single_detected;
  std::optional<double> improvement_over_best_single;  // (system - best) / best
  std::optional<double> improvement_over_mean_single;  // (system - mean) / mean
  std::optional<double> adaptive_cpu_ms_per_frame;
  std::optional<double> all_threads_cpu_ms_per_frame;
  std::optional<double> cpu_saving;  // 1 - adaptive / all-threads
};

OverallSummary summarize(const EvalReport& report);
// Every clip's calibration of `agent` under `mode`, pooled (the report's
// table and the reliability diagrams).
// With `calibrated`, of its calibrated probabilities.
CalibrationMetrics pooled_calibration(const EvalReport& report, const std::string& mode,
                                      const std::string& agent, bool calibrated = false);
// The decisions' confidence against their being right, under `mode`, pooled.
CalibrationMetrics pooled_decision_calibration(const EvalReport& report, const std::string& mode);
nlohmann::json to_json(const EvalReport& report);
std::string to_markdown(const EvalReport& report);

}  // namespace monocle

#endif
