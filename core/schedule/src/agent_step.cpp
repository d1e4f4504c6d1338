#include "monocle/schedule/agent_step.hpp"

#include "monocle/agent/danger_rule.hpp"

#include <algorithm>

namespace monocle {
namespace {

class EveryFrameRule final : public EstimationRule {
 public:
  [[nodiscard]] bool due(const AgentInstance& /*agent*/, const monocle_frame& /*frame*/,
                         const AgentFrameReport& /*report*/,
                         std::span<const Message* const> /*messages*/) override {
    return true;
  }
};

// Starts `report` for a new frame: clears this frame's fields and keeps the
// carried result. Returns false if the agent is quarantined (nothing to run).
bool begin_agent_frame(const AgentInstance& agent, AgentFrameReport& report) noexcept {
  report.agent_id = agent.id();  // same text every frame: reuses its buffer
  report.weight = agent.weight();
  report.evaluated = false;
  report.ran = false;
  report.confidence_cpu_ms = 0.0;
  report.process_cpu_ms = 0.0;
  report.process_wall_ms = 0.0;
  report.error.clear();
  report.quarantined = agent.quarantined();
  return !report.quarantined;
}

void deliver_messages(AgentInstance& agent, std::span<const Message* const> messages) {
  for (const Message* message : messages) {
    if (is_for(agent, *message)) agent.deliver(*message);
  }
}

// The cheap confidence check into `report`. Returns whether it succeeded.
bool check_confidence(AgentInstance& agent, const monocle_frame& frame, AgentFrameReport& report) {
  float confidence = 0.0F;
  const CallOutcome gate = agent.evaluate_confidence(frame, confidence);
  report.confidence_cpu_ms = gate.cpu_ms;
  report.evaluated = gate.ok;
  report.gate_confidence = confidence;
  if (!gate.ok) report.error = gate.error;
  report.quarantined = agent.quarantined();
  return gate.ok;
}

// The full estimation into `report`: a fresh result on success (its
// obstacle flag judged by the frame's danger rule when it carries a distance
// or a TTC), the error (and the previous result kept) on failure.
void run_estimation(AgentInstance& agent, const monocle_frame& frame, AgentFrameReport& report) {
  monocle_result fresh{};
  const CallOutcome full = agent.process(frame, fresh);
  report.process_cpu_ms = full.cpu_ms;
  report.process_wall_ms = full.wall_ms;
  if (full.ok) {
    // The one meaning of "obstacle", whoever wrote the agent.
    if (frame.danger != nullptr) apply_danger_rule(*frame.danger, fresh);
    report.ran = true;
    report.has_result = true;
    report.result_frame = frame.sequence;
    report.result_t = frame.timestamp_s;
    report.result_gate_confidence = report.gate_confidence;
    report.result = fresh;
  } else {
    report.error = full.error;
  }
  report.quarantined = agent.quarantined();
}

void record_step_failure(AgentFrameReport& report) noexcept {
  report.ran = false;
  try {
    report.error = "the host failed while running this agent's frame (out of memory?)";
  } catch (...) {
    report.error.clear();
  }
}

}  // namespace

EstimationRule& every_frame_rule() noexcept {
  static EveryFrameRule rule;
  return rule;
}

void order_for_delivery(const std::vector<Message>& messages,
                        std::vector<const Message*>& ordered) {
  ordered.clear();
  for (const Message& message : messages) ordered.push_back(&message);
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const Message* a, const Message* b) { return a->sender < b->sender; });
}

bool is_for(const AgentInstance& agent, const Message& message) noexcept {
  return message.sender != agent.id() && (message.is_broadcast() || message.receiver == agent.id());
}

void run_agent_step(AgentInstance& agent, const monocle_frame& frame,
                    std::span<const Message* const> messages, EstimationRule& rule,
                    AgentFrameReport& report) noexcept {
  try {
    if (begin_agent_frame(agent, report)) {
      deliver_messages(agent, messages);
      if (check_confidence(agent, frame, report) && rule.due(agent, frame, report, messages)) {
        run_estimation(agent, frame, report);
        rule.estimated();
      }
    }
    report.period = rule.period();
  } catch (...) {
    record_step_failure(report);
  }
}

void refresh_agent_step(AgentInstance& agent, const monocle_frame& frame, EstimationRule& rule,
                        AgentFrameReport& report) noexcept {
  try {
    if (agent.quarantined()) return;
    run_estimation(agent, frame, report);
    rule.estimated();
    report.period = rule.period();
  } catch (...) {
    record_step_failure(report);
  }
}

void carry_forward(const AgentInstance& agent, AgentFrameReport& report) noexcept {
  (void)begin_agent_frame(agent, report);
}

}  // namespace monocle
