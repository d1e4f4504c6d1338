#include "monocle/core/scheduler.hpp"

#include "monocle/core/agent_frame_steps.hpp"

#include <algorithm>

namespace monocle {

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

bool begin_agent_frame(const AgentInstance& agent, AgentFrameReport& report) noexcept {
  report.agent = &agent;
  report.evaluated = false;
  report.ran = false;
  report.confidence_cpu_ms = 0.0;
  report.process_cpu_ms = 0.0;
  report.error.clear();
  report.quarantined = agent.quarantined();
  return !report.quarantined;
}

void deliver_messages(AgentInstance& agent, std::span<const Message* const> messages) {
  for (const Message* message : messages) {
    if (is_for(agent, *message)) agent.deliver(*message);
  }
}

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

void run_estimation(AgentInstance& agent, const monocle_frame& frame, AgentFrameReport& report) {
  monocle_result fresh{};
  const CallOutcome full = agent.process(frame, fresh);
  report.process_cpu_ms = full.cpu_ms;
  if (full.ok) {
    report.ran = true;
    report.has_result = true;
    report.result_frame = frame.sequence;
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

void run_agent_on_frame(AgentInstance& agent, const monocle_frame& frame,
                        const std::vector<Message>& messages, bool run_full,
                        AgentFrameReport& report) noexcept {
  try {
    if (!begin_agent_frame(agent, report)) return;
    for (const Message& message : messages) {
      if (is_for(agent, message)) agent.deliver(message);
    }
    if (check_confidence(agent, frame, report) && run_full) run_estimation(agent, frame, report);
  } catch (...) {
    record_step_failure(report);
  }
}

namespace {

class SequentialScheduler final : public Scheduler {
 public:
  explicit SequentialScheduler(const std::vector<std::unique_ptr<AgentInstance>>& agents)
      : agents_(agents) {}

  void run_frame(const monocle_frame& frame, const std::vector<Message>& messages,
                 std::vector<AgentFrameReport>& reports) override {
    reports.resize(agents_.size());
    for (size_t i = 0; i < agents_.size(); ++i) {
      reports[i].period = 1;
      run_agent_on_frame(*agents_[i], frame, messages, true, reports[i]);
    }
  }
  [[nodiscard]] const char* name() const noexcept override { return "sequential"; }

 private:
  const std::vector<std::unique_ptr<AgentInstance>>& agents_;
};

}  // namespace

std::unique_ptr<Scheduler> make_sequential_scheduler(
    const std::vector<std::unique_ptr<AgentInstance>>& agents) {
  return std::make_unique<SequentialScheduler>(agents);
}

}  // namespace monocle
