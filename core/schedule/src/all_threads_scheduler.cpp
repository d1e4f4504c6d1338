#include "monocle/schedule/all_threads_scheduler.hpp"

#include "monocle/schedule/agent_step.hpp"
#include "monocle/schedule/scheduler.hpp"

#include <semaphore>
#include <span>
#include <stop_token>
#include <thread>

namespace monocle {
namespace {

// One agent on its own thread, kept alive for the whole run (creating a
// thread per frame would cost more than some agents' work) and fed one
// frame at a time: start() hands the frame over, wait() joins it.
class DedicatedWorker {
 public:
  explicit DedicatedWorker(AgentInstance& agent)
      : agent_(agent), thread_([this](const std::stop_token& stop) { loop(stop); }) {}
  DedicatedWorker(const DedicatedWorker&) = delete;
  DedicatedWorker& operator=(const DedicatedWorker&) = delete;
  DedicatedWorker(DedicatedWorker&&) = delete;
  DedicatedWorker& operator=(DedicatedWorker&&) = delete;
  ~DedicatedWorker() {
    thread_.request_stop();
    start_.release();  // wake it so it sees the stop; the jthread then joins
  }

  // [host-main] The frame and messages must stay valid until wait() returns.
  void start(const monocle_frame& frame, std::span<const Message* const> messages) noexcept {
    frame_ = &frame;
    messages_ = messages;
    start_.release();
  }
  void wait() noexcept { done_.acquire(); }
  // [host-main, after wait()]
  [[nodiscard]] const AgentFrameReport& report() const noexcept { return report_; }

 private:
  void loop(const std::stop_token& stop) noexcept {
    while (true) {
      start_.acquire();
      if (stop.stop_requested()) return;
      run_agent_step(agent_, *frame_, messages_, every_frame_rule(), report_);
      done_.release();
    }
  }

  AgentInstance& agent_;
  AgentFrameReport report_;                   // [worker while started, host-main after wait]
  const monocle_frame* frame_ = nullptr;      // borrowed for one frame
  std::span<const Message* const> messages_;  // borrowed for one frame
  std::binary_semaphore start_{0};
  std::binary_semaphore done_{0};
  std::jthread thread_;  // last: starts once everything it uses exists, joins first
};

class AllThreadsScheduler final : public Scheduler {
 public:
  explicit AllThreadsScheduler(const std::vector<std::unique_ptr<AgentInstance>>& agents) {
    workers_.reserve(agents.size());
    for (const auto& agent : agents) workers_.push_back(std::make_unique<DedicatedWorker>(*agent));
  }

  void run_frame(const monocle_frame& frame, const std::vector<Message>& messages,
                 std::vector<AgentFrameReport>& reports) override {
    order_for_delivery(messages, ordered_);
    for (const auto& worker : workers_) worker->start(frame, ordered_);
    // Joined per frame, like the paper's baseline threads: every agent's
    // result is in before the host decides, so replays are repeatable.
    reports.resize(workers_.size());
    for (size_t i = 0; i < workers_.size(); ++i) {
      workers_[i]->wait();
      reports[i] = workers_[i]->report();
    }
  }
  [[nodiscard]] const char* name() const noexcept override { return "all-threads"; }

 private:
  std::vector<std::unique_ptr<DedicatedWorker>> workers_;
  std::vector<const Message*> ordered_;
};

}  // namespace

std::unique_ptr<Scheduler> make_all_threads_scheduler(
    const std::vector<std::unique_ptr<AgentInstance>>& agents) {
  return std::make_unique<AllThreadsScheduler>(agents);
}

}  // namespace monocle
