// Agent reports as the scheduler fills them, for arbiter tests: no plugin,
// no agent instance, the arbiter is a pure policy over reports.
#ifndef MONOCLE_TESTS_AGENT_REPORTS_HPP
#define MONOCLE_TESTS_AGENT_REPORTS_HPP

#include <monocle/agent/agent_report.hpp>
#include <monocle/ontology/confidence_calibration.hpp>

#include <initializer_list>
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

// A calibration that takes every named agent's confidence as calibrated
// already (an identity Platt map), weight 1, no bias: arbiter tests that
// isolate the fusion itself.
inline ConfidenceCalibration identity_calibration(std::initializer_list<const char*> ids) {
  ConfidenceCalibration calibration;
  for (const char* id : ids) {
    AgentCalibration agent;
    agent.agent_id = id;
    agent.version = "1.0.0";
    agent.any_answer = ConfidenceMap{};  // platt a=1, b=0: p = confidence
    calibration.agents.push_back(agent);
  }
  return calibration;
}

}  // namespace monocle::test

#endif
