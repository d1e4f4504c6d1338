// A run's decisions as the evaluation scores and draws them: taken from each
// decision line as the session produces it, or read back from a JSONL file.
#ifndef MONOCLE_EVAL_TRACE_HPP
#define MONOCLE_EVAL_TRACE_HPP

#include "monocle/eval/metrics.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

struct AgentTrace {
  double confidence = 0.0;  // the confidence the arbiter used on this frame
  // Under the calibrated and fused arbiters: the calibrated probability
  // that its answer is right (absent without an entry for the agent).
  std::optional<double> calibrated_confidence;
  bool ran = false;
  std::optional<bool> obstacle;
  std::optional<double> distance_m;          // its latest result's, when it has one
  std::optional<double> ttc_s;               // finite TTC of its latest result
  std::optional<std::array<int, 4>> region;  // x, y, width, height in frame pixels
  std::optional<std::array<double, 2>> foe;  // focus of expansion, frame pixels
  std::vector<float> free_space_m;           // +infinity where the line has null
};

struct FrameTrace {
  uint64_t frame = 0;
  double t = 0.0;
  bool known = false;  // false: the decision was "unknown"
  bool obstacle = false;
  std::optional<std::string> agent;  // the chosen agent
  double confidence = 0.0;
  std::optional<double> ttc_s;
  std::optional<double> distance_m;
  std::map<std::string, AgentTrace> agents;
};

// One decision line (output/decision_json.hpp). Throws nlohmann::json's
// exceptions when the object is not a decision.
FrameTrace frame_trace_of(const nlohmann::json& json);

// Throws InputError naming file:line when a line is not a decision object.
std::vector<FrameTrace> read_decision_trace(const std::filesystem::path& file);

// The per-frame outcomes score_clip compares with labels, indexed by frame.
std::vector<FrameOutcome> outcomes_of(const std::vector<FrameTrace>& trace);

}  // namespace monocle

#endif
