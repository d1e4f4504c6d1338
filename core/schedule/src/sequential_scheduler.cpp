#include "monocle/schedule/sequential_scheduler.hpp"

#include "monocle/schedule/agent_step.hpp"

namespace monocle {
namespace {

class SequentialScheduler final : public Scheduler {
 public:
  explicit SequentialScheduler(const std::vector<std::unique_ptr<AgentInstance>>& agents)
      : agents_(agents) {}

  void run_frame(const monocle_frame& frame, const std::vector<Message>& messages,
                 std::vector<AgentFrameReport>& reports) override {
    order_for_delivery(messages, ordered_);
    reports.resize(agents_.size());
    for (size_t i = 0; i < agents_.size(); ++i) {
      run_agent_step(*agents_[i], frame, ordered_, every_frame_rule(), reports[i]);
    }
  }
  [[nodiscard]] const char* name() const noexcept override { return "sequential"; }

 private:
  const std::vector<std::unique_ptr<AgentInstance>>& agents_;
  std::vector<const Message*> ordered_;
};

}  // namespace

std::unique_ptr<Scheduler> make_sequential_scheduler(
    const std::vector<std::unique_ptr<AgentInstance>>& agents) {
  return std::make_unique<SequentialScheduler>(agents);
}

}  // namespace monocle
