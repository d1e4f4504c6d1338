#include "monocle/core/scheduler.hpp"

namespace monocle {

void run_agent_on_frame(AgentInstance& agent, const monocle_frame& frame,
                        const std::vector<Message>& messages, bool run_full,
                        AgentFrameReport& report) noexcept {
  report.agent = &agent;
  report.evaluated = false;
  report.ran = false;
  report.confidence_cpu_ms = 0.0;
  report.process_cpu_ms = 0.0;
  report.error.clear();
  report.quarantined = agent.quarantined();
  if (report.quarantined) return;

  for (const Message& message : messages) {
    if (message.sender != agent.id() && (message.is_broadcast() || message.receiver == agent.id())) {
      agent.deliver(message);
    }
  }
  float confidence = 0.0F;
  const CallOutcome gate = agent.evaluate_confidence(frame, confidence);
  report.confidence_cpu_ms = gate.cpu_ms;
  report.evaluated = gate.ok;
  report.gate_confidence = confidence;
  if (!gate.ok) {
    report.error = gate.error;
    report.quarantined = agent.quarantined();
    return;
  }
  if (run_full) {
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
  }
  report.quarantined = agent.quarantined();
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
