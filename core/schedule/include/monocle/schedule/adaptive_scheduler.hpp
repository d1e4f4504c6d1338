// The paper's schedule: every frame each agent judges the scene (its cheap
// confidence check), and runs its full estimation at an execution rate
// derived from that judgement (execution_rate.hpp). Agents run concurrently
// on a Boost.Asio thread pool, one strand per agent so no agent is ever
// called from two threads at once. See docs/scheduling.md.
#ifndef MONOCLE_SCHEDULE_ADAPTIVE_SCHEDULER_HPP
#define MONOCLE_SCHEDULE_ADAPTIVE_SCHEDULER_HPP

#include "monocle/agent/agent_instance.hpp"
#include "monocle/schedule/scheduler.hpp"
#include "monocle/schedule/scheduler_options.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace monocle {

// What the scheduler did, for tests and the benchmark.
struct AdaptiveSchedulerStats {
  uint64_t frames = 0;
  uint64_t busy_skips = 0;  // realtime: frames an agent missed because it was still busy
  // The most frames ever handed to one agent and not yet finished by it:
  // stays at 1 however slow an agent is (latest frame wins, nothing queues).
  int max_pending_per_agent = 0;
};

class AdaptiveScheduler final : public Scheduler {
 public:
  AdaptiveScheduler(const std::vector<std::unique_ptr<AgentInstance>>& agents, int threads,
                    const SchedulerOptions& options);
  // Waits for work in flight (it uses the agents), as settle(); keeps its
  // threads and lanes alive if a call was abandoned (hang_guard.hpp).
  ~AdaptiveScheduler() override;
  AdaptiveScheduler(const AdaptiveScheduler&) = delete;
  AdaptiveScheduler& operator=(const AdaptiveScheduler&) = delete;
  AdaptiveScheduler(AdaptiveScheduler&&) = delete;
  AdaptiveScheduler& operator=(AdaptiveScheduler&&) = delete;

  void run_frame(const monocle_frame& frame, const std::vector<Message>& messages,
                 std::vector<AgentFrameReport>& reports) override;
  bool refresh(size_t index, const monocle_frame& frame,
               std::vector<AgentFrameReport>& reports) override;
  [[nodiscard]] const char* name() const noexcept override;
  void settle() noexcept override;
  [[nodiscard]] uint64_t abandoned_calls() const noexcept override;
  [[nodiscard]] uint64_t abandonments() const noexcept override;

  // [host-main] A consistent snapshot.
  [[nodiscard]] AdaptiveSchedulerStats stats() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace monocle

#endif
