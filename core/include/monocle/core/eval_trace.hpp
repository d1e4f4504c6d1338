// A run's decisions read back from its JSONL file: what the evaluation
// scores and draws.
#ifndef MONOCLE_CORE_EVAL_TRACE_HPP
#define MONOCLE_CORE_EVAL_TRACE_HPP

#include "eval_metrics.hpp"

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

struct AgentTrace {
  double confidence = 0.0;  // the confidence the arbiter used on this frame
  bool ran = false;
  std::optional<bool> obstacle;
  std::optional<std::array<int, 4>> region;  // x, y, width, height in frame pixels
};

struct FrameTrace {
  uint64_t frame = 0;
  double t = 0.0;
  bool obstacle = false;
  std::optional<std::string> agent;  // the chosen agent
  double confidence = 0.0;
  std::optional<double> ttc_s;
  std::map<std::string, AgentTrace> agents;
};

// Throws InputError naming file:line when a line is not a decision object.
std::vector<FrameTrace> read_decision_trace(const std::filesystem::path& file);

// The per-frame outcomes score_clip compares with labels, indexed by frame.
std::vector<FrameOutcome> outcomes_of(const std::vector<FrameTrace>& trace);

}  // namespace monocle

#endif
