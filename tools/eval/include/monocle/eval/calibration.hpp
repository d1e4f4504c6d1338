// Does an agent's confidence mean what docs/agents.md promises, "the
// probability that its obstacle answer is right"? Measured per agent over
// the frames it answered afresh: the Brier score of its confidence against
// whether its answer matched the labels, and the expected calibration error
// over equal-width confidence bins (docs/evaluation.md).
#ifndef MONOCLE_EVAL_CALIBRATION_HPP
#define MONOCLE_EVAL_CALIBRATION_HPP

#include "monocle/eval/labels.hpp"
#include "monocle/eval/trace.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

inline constexpr size_t kCalibrationBins = 10;

struct CalibrationBin {
  uint64_t count = 0;
  double confidence_sum = 0.0;  // sum of the stated confidences
  double right_sum = 0.0;       // answers that matched the labels
};

struct CalibrationMetrics {
  std::array<CalibrationBin, kCalibrationBins> bins{};
  double squared_error_sum = 0.0;  // sum of (confidence - right)^2

  [[nodiscard]] uint64_t samples() const noexcept;
  // Mean squared gap between confidence and outcome; empty without samples.
  [[nodiscard]] std::optional<double> brier() const noexcept;
  // Sum over bins of |mean confidence - share right| weighted by the bin's share.
  [[nodiscard]] std::optional<double> expected_calibration_error() const noexcept;
  void add(const CalibrationMetrics& other) noexcept;
};

// Agent `agent_id` in `trace`: every frame where it ran afresh with an
// estimate (confidence at least the arbiter's kLeastEstimateConfidence) and
// the labels define an answer.
// With `calibrated`, its calibrated probabilities instead of its stated
// confidences, on the frames that have one.
CalibrationMetrics calibration_of(const std::vector<FrameLabel>& labels,
                                  const std::vector<FrameTrace>& trace, const std::string& agent_id,
                                  bool calibrated = false);

// The decision's own confidence against whether the decision was right,
// over the frames with a known decision and a label.
CalibrationMetrics decision_calibration_of(const std::vector<FrameLabel>& labels,
                                           const std::vector<FrameTrace>& trace);

}  // namespace monocle

#endif
