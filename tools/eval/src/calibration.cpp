#include "monocle/eval/calibration.hpp"

#include "monocle/decide/arbiter.hpp"

#include <algorithm>
#include <cmath>

namespace monocle {

uint64_t CalibrationMetrics::samples() const noexcept {
  uint64_t total = 0;
  for (const CalibrationBin& bin : bins) total += bin.count;
  return total;
}

std::optional<double> CalibrationMetrics::brier() const noexcept {
  const uint64_t total = samples();
  if (total == 0) return std::nullopt;
  return squared_error_sum / static_cast<double>(total);
}

std::optional<double> CalibrationMetrics::expected_calibration_error() const noexcept {
  const uint64_t total = samples();
  if (total == 0) return std::nullopt;
  double error = 0.0;
  for (const CalibrationBin& bin : bins) {
    if (bin.count == 0) continue;
    const auto count = static_cast<double>(bin.count);
    error += count / static_cast<double>(total) *
             std::fabs(bin.confidence_sum / count - bin.right_sum / count);
  }
  return error;
}

void CalibrationMetrics::add(const CalibrationMetrics& other) noexcept {
  for (size_t i = 0; i < kCalibrationBins; ++i) {
    bins[i].count += other.bins[i].count;
    bins[i].confidence_sum += other.bins[i].confidence_sum;
    bins[i].right_sum += other.bins[i].right_sum;
  }
  squared_error_sum += other.squared_error_sum;
}

namespace {

void add_sample(CalibrationMetrics& metrics, double stated, bool right_answer) {
  const double confidence = std::clamp(stated, 0.0, 1.0);
  const double right = right_answer ? 1.0 : 0.0;
  const size_t index =
      std::min(kCalibrationBins - 1, static_cast<size_t>(confidence * kCalibrationBins));
  CalibrationBin& bin = metrics.bins[index];
  ++bin.count;
  bin.confidence_sum += confidence;
  bin.right_sum += right;
  metrics.squared_error_sum += (confidence - right) * (confidence - right);
}

}  // namespace

CalibrationMetrics calibration_of(const std::vector<FrameLabel>& labels,
                                  const std::vector<FrameTrace>& trace, const std::string& agent_id,
                                  bool calibrated) {
  CalibrationMetrics metrics;
  for (const FrameTrace& frame : trace) {
    if (frame.frame >= labels.size() || !labels[frame.frame].obstacle.has_value()) continue;
    const auto it = frame.agents.find(agent_id);
    // Carried results are the same answer again: count each answer once.
    if (it == frame.agents.end() || !it->second.ran || !it->second.obstacle.has_value()) continue;
    // Below the arbiter's least estimate confidence the agent says it cannot
    // tell yet: no answer to be right or wrong about.
    if (it->second.confidence < kLeastEstimateConfidence) continue;
    if (calibrated && !it->second.calibrated_confidence.has_value()) continue;
    const double confidence =
        calibrated ? *it->second.calibrated_confidence : it->second.confidence;
    add_sample(metrics, confidence, *it->second.obstacle == *labels[frame.frame].obstacle);
  }
  return metrics;
}

CalibrationMetrics decision_calibration_of(const std::vector<FrameLabel>& labels,
                                           const std::vector<FrameTrace>& trace) {
  CalibrationMetrics metrics;
  for (const FrameTrace& frame : trace) {
    if (!frame.known || frame.frame >= labels.size() || !labels[frame.frame].obstacle) continue;
    add_sample(metrics, frame.confidence, frame.obstacle == *labels[frame.frame].obstacle);
  }
  return metrics;
}

}  // namespace monocle
