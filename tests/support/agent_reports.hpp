// Agent reports as the scheduler fills them, for arbiter tests: no plugin,
// no agent instance, the arbiter is a pure policy over reports.
#ifndef MONOCLE_TESTS_AGENT_REPORTS_HPP
#define MONOCLE_TESTS_AGENT_REPORTS_HPP

#include <monocle/agent/agent_report.hpp>

#include <string>

namespace monocle::test {

// A fresh answer of agent `id` this frame.
inline AgentFrameReport fresh_answer(const std::string& id, float confidence, bool obstacle,
                                     double weight = 1.0) {
  AgentFrameReport report;
  report.agent_id = id;
  report.weight = weight;
  report.evaluated = true;
  report.ran = true;
  report.has_result = true;
  report.result.confidence = confidence;
  report.gate_confidence = confidence;
  report.result.obstacle = obstacle ? 1 : 0;
  return report;
}

}  // namespace monocle::test

#endif
