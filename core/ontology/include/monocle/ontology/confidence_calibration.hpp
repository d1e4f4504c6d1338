// A confidence calibration: per agent, the measured probability that its
// obstacle answer is right given the confidence it states, as fitted by
// `monocle calibrate-confidence` on labelled clips and referenced from the
// ontology (host.calibration). The arbiters `calibrated` and `fused` read it
// (docs/calibration.md).
#ifndef MONOCLE_ONTOLOGY_CONFIDENCE_CALIBRATION_HPP
#define MONOCLE_ONTOLOGY_CONFIDENCE_CALIBRATION_HPP

#include "monocle/base/diagnostics.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace monocle {

// Calibrated probabilities stay inside [kLeastProbability, 1 - kLeastProbability]:
// no finite sample proves an answer always or never right, and the fused
// arbiter's log-odds stay finite.
inline constexpr double kLeastProbability = 0.01;

enum class CalibrationMethod {
  isotonic,  // a non-decreasing step curve through the measured bins (pool adjacent violators)
  platt,     // a logistic curve of the confidence's log-odds: sigmoid(a * logit(c) + b)
};

// One map from stated confidence to the probability of being right.
struct ConfidenceMap {
  CalibrationMethod method = CalibrationMethod::platt;
  // isotonic: the knots, confidence ascending and probability non-decreasing;
  // linear between knots, flat beyond the first and last.
  std::vector<double> knot_confidence;
  std::vector<double> knot_probability;
  // platt: the curve's slope and offset on log-odds.
  double a = 1.0;
  double b = 0.0;
  uint64_t samples = 0;  // answers it was fitted on

  // [any thread] The probability that an answer given with `confidence` is
  // right, within [kLeastProbability, 1 - kLeastProbability].
  [[nodiscard]] double probability(double confidence) const noexcept;
};

// What one agent's answers mean, measured.
struct AgentCalibration {
  std::string agent_id;
  std::string version;  // the plugin version it was fitted for
  // Either one map for every answer, or one per answer when the agent's
  // "obstacle" and "clear" answers are right at different rates.
  std::optional<ConfidenceMap> any_answer;
  std::optional<ConfidenceMap> obstacle_answer;
  std::optional<ConfidenceMap> clear_answer;
  double fused_weight = 1.0;  // its log-odds weight in the fused arbiter
  // Median relative error of its distances and TTCs where the labels have
  // one: the fused arbiter takes the distance (TTC) of the agent in favour
  // of the decision that measures it best.
  std::optional<double> distance_error;
  std::optional<double> ttc_error;
  SourceMark mark;  // where its entry starts in the file

  // [any thread] The probability that `obstacle` said with `confidence` is right.
  [[nodiscard]] double probability_right(bool obstacle, double confidence) const noexcept;
};

struct ConfidenceCalibration {
  std::filesystem::path file;
  std::string command;                 // the command that wrote the file
  std::vector<std::string> fitted_on;  // names of the clips it was fitted on
  std::vector<AgentCalibration> agents;
  double fused_bias = 0.0;  // the fused arbiter's log-odds offset

  [[nodiscard]] const AgentCalibration* find(std::string_view agent_id) const noexcept;
};

// Reads a calibration file. Throws InputError listing every problem with
// file:line:column; a missing file is named with `given_by`.
ConfidenceCalibration load_confidence_calibration(const std::filesystem::path& file,
                                                  std::string_view given_by);
// The same for a calibration file's text, named `file` in the diagnostics
// (the fuzzer's entry point).
ConfidenceCalibration parse_confidence_calibration(const std::string& text,
                                                   const std::filesystem::path& file);

// The file's text, as load_confidence_calibration reads it back.
std::string confidence_calibration_text(const ConfidenceCalibration& calibration);

}  // namespace monocle

#endif
