// Capture-to-decision latency over a run: each frame's time from when the
// source captured it (CapturedFrame::captured_at) to when its decision was
// written, summed up as percentiles for the run summary. The same record
// keeps each agent's process() wall times (AgentRunStats::process_wall).
#ifndef MONOCLE_OUTPUT_LATENCY_RECORD_HPP
#define MONOCLE_OUTPUT_LATENCY_RECORD_HPP

#include "monocle/output/run_summary.hpp"

#include <chrono>
#include <optional>
#include <vector>

namespace monocle {

class LatencyRecord {
 public:
  void add(std::chrono::steady_clock::duration latency);
  void add_ms(double ms);
  // None before the first decision.
  [[nodiscard]] std::optional<LatencySummary> summary() const;

 private:
  std::vector<float> ms_;  // in decision order: early and late parts compare
};

}  // namespace monocle

#endif
