#include "monocle/schedule/all_threads_scheduler.hpp"

#include "monocle/agent/call_deadline.hpp"
#include "monocle/schedule/agent_step.hpp"
#include "monocle/schedule/hang_guard.hpp"
#include "monocle/schedule/scheduler.hpp"

#include <algorithm>
#include <optional>
#include <semaphore>
#include <span>
#include <stop_token>
#include <thread>

namespace monocle {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// One agent on its own thread, kept alive for the whole run (creating a
// thread per frame would cost more than some agents' work) and fed one
// frame at a time: start() hands the frame over, wait_for() joins it.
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

  // [host-main] The frame and messages must stay valid until the work is
  // joined (or, abandoned, for the rest of the process).
  void start(const monocle_frame& frame, std::span<const Message* const> messages,
             std::optional<double> period_s) noexcept {
    frame_ = &frame;
    messages_ = messages;
    deadline_ = deadline_rule_.deadline(period_s);
    started_at_ = Clock::now();
    pending_ = true;
    start_.release();
  }
  // [host-main] Whether the work handed over has finished, waiting up to
  // `patience` for it; true also when nothing is pending.
  bool wait_for(milliseconds patience) noexcept {
    if (!pending_) return true;
    if (!done_.try_acquire_for(patience)) return false;
    pending_ = false;
    deadline_rule_.record(
        std::chrono::duration<double, std::milli>(Clock::now() - started_at_).count());
    return true;
  }
  // [host-main] Past its deadline: quarantined, left running, never started again.
  void abandon(const char* why, uint64_t frame) noexcept {
    abandoned_ = true;
    abandon_call(agent_, why, running(), deadline_, frame);
  }
  [[nodiscard]] bool overdue() const noexcept { return pending_ && running() > deadline_; }
  // [host-main] Abandoned and its call not come back within `patience`.
  bool still_running_after(milliseconds patience) noexcept {
    if (!abandoned_ || !pending_) return false;
    if (!done_.try_acquire_for(patience)) return true;
    pending_ = false;
    return false;
  }
  [[nodiscard]] bool pending() const noexcept { return pending_; }
  // [host-main] Abandoned, and its call not come back as last looked at.
  [[nodiscard]] bool still_running_after_now() const noexcept { return abandoned_ && pending_; }
  [[nodiscard]] bool abandoned() const noexcept { return abandoned_; }
  [[nodiscard]] AgentInstance& agent() const noexcept { return agent_; }
  // [host-main, after wait_for() returned true]
  [[nodiscard]] const AgentFrameReport& report() const noexcept { return report_; }

 private:
  [[nodiscard]] milliseconds running() const noexcept {
    return std::chrono::duration_cast<milliseconds>(Clock::now() - started_at_);
  }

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
  // [host-main] the hang guard (hang_guard.hpp)
  CallDeadline deadline_rule_{CallDeadline::kInProcessFloor};
  milliseconds deadline_{CallDeadline::kCeiling};
  Clock::time_point started_at_;
  bool pending_ = false;
  bool abandoned_ = false;
  std::binary_semaphore start_{0};
  std::binary_semaphore done_{0};
  std::jthread thread_;  // last: starts once everything it uses exists, joins first
};

class AllThreadsScheduler final : public Scheduler {
 public:
  AllThreadsScheduler(const std::vector<std::unique_ptr<AgentInstance>>& agents,
                      const SchedulerOptions& options)
      : options_(options) {
    workers_.reserve(agents.size());
    for (const auto& agent : agents) workers_.push_back(std::make_unique<DedicatedWorker>(*agent));
  }
  AllThreadsScheduler(const AllThreadsScheduler&) = delete;
  AllThreadsScheduler& operator=(const AllThreadsScheduler&) = delete;
  AllThreadsScheduler(AllThreadsScheduler&&) = delete;
  AllThreadsScheduler& operator=(AllThreadsScheduler&&) = delete;
  ~AllThreadsScheduler() override {
    settle();
    // A worker whose abandoned call is still running may yet return into
    // itself and its agent: it is kept, thread and all, for the rest of the
    // process (hang_guard.hpp); the others are joined.
    for (auto& worker : workers_) {
      if (worker->still_running_after(milliseconds(0))) {
        (void)worker.release();  // NOLINT(bugprone-unused-return-value): kept alive on purpose
      }
    }
  }

  void run_frame(const monocle_frame& frame, const std::vector<Message>& messages,
                 std::vector<AgentFrameReport>& reports) override {
    order_for_delivery(messages, ordered_);
    last_frame_ = frame.sequence;
    const std::optional<double> period =
        std::chrono::duration<double>(options_.frame_budget).count();
    for (const auto& worker : workers_) {
      // A worker still pending was cut short by a stop; it is joined below.
      if (!worker->abandoned() && !worker->pending()) worker->start(frame, ordered_, period);
    }
    // Joined per frame, like the paper's baseline threads: every agent's
    // result is in before the host decides, so replays are repeatable.
    reports.resize(workers_.size());
    for (size_t i = 0; i < workers_.size(); ++i) {
      DedicatedWorker& worker = *workers_[i];
      if (!worker.abandoned() && join(worker, frame.sequence, false)) {
        reports[i] = worker.report();
      } else {
        carry_forward(worker.agent(), reports[i]);  // stuck, or cut short by a stop
      }
    }
  }
  [[nodiscard]] const char* name() const noexcept override { return "all-threads"; }

  void settle() noexcept override {
    for (const auto& worker : workers_) {
      if (!worker->abandoned()) (void)join(*worker, last_frame_, true);
    }
    const auto until = Clock::now() + kAbandonedGrace;
    for (const auto& worker : workers_) {
      const auto left = std::chrono::duration_cast<milliseconds>(until - Clock::now());
      (void)worker->still_running_after(std::max(left, milliseconds(0)));
    }
  }
  [[nodiscard]] uint64_t abandoned_calls() const noexcept override {
    uint64_t count = 0;
    for (const auto& worker : workers_) count += worker->still_running_after_now() ? 1 : 0;
    return count;
  }
  [[nodiscard]] uint64_t abandonments() const noexcept override {
    uint64_t count = 0;
    for (const auto& worker : workers_) count += worker->abandoned() ? 1 : 0;
    return count;
  }

 private:
  // Waits for the worker's work: true when it finished. False when it
  // overran its deadline (abandoned), or when a stop was asked for: at once
  // in a frame (`settling` false), after kStopGrace when settling
  // (abandoned then).
  bool join(DedicatedWorker& worker, uint64_t frame, bool settling) noexcept {
    std::optional<Clock::time_point> stop_seen;
    while (!worker.wait_for(kStopPoll)) {
      if (worker.overdue()) {
        abandon(worker, "hang", frame);
        return false;
      }
      if (options_.stop != nullptr && options_.stop->load()) {
        if (!settling) return false;
        const auto now = Clock::now();
        if (!stop_seen.has_value()) stop_seen = now;
        if (now - *stop_seen > kStopGrace) {
          abandon(worker, "interrupted", frame);
          return false;
        }
      }
    }
    return true;
  }

  void abandon(DedicatedWorker& worker, const char* why, uint64_t frame) noexcept {
    worker.abandon(why, frame);
    retired_orders_.retire(ordered_);
  }

  SchedulerOptions options_;
  std::vector<std::unique_ptr<DedicatedWorker>> workers_;
  std::vector<const Message*> ordered_;  // this frame's messages, in delivery order
  RetiredStorage<std::vector<const Message*>> retired_orders_;  // read by abandoned calls
  uint64_t last_frame_ = 0;
};

}  // namespace

std::unique_ptr<Scheduler> make_all_threads_scheduler(
    const std::vector<std::unique_ptr<AgentInstance>>& agents, const SchedulerOptions& options) {
  return std::make_unique<AllThreadsScheduler>(agents, options);
}

}  // namespace monocle
