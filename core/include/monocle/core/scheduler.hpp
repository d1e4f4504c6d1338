// Runs the agents on each frame. Implementations decide which agents run
// their full estimation and on which threads; all of them fill one report per
// agent and return only when the frame's work is done, so file replays give
// the same decisions for the same input and config.
#ifndef MONOCLE_CORE_SCHEDULER_HPP
#define MONOCLE_CORE_SCHEDULER_HPP

#include "agent_instance.hpp"
#include "frame_report.hpp"

#include <memory>
#include <vector>

namespace monocle {

class Scheduler {
 public:
  Scheduler() = default;
  Scheduler(const Scheduler&) = delete;
  Scheduler& operator=(const Scheduler&) = delete;
  Scheduler(Scheduler&&) = delete;
  Scheduler& operator=(Scheduler&&) = delete;
  virtual ~Scheduler() = default;

  // [host-main] Runs every agent on `frame`, delivering `messages` first, and
  // updates `reports` (one per agent, same order as the agents given at
  // construction; results not refreshed this frame are carried forward).
  virtual void run_frame(const monocle_frame& frame, const std::vector<Message>& messages,
                         std::vector<AgentFrameReport>& reports) = 0;
  [[nodiscard]] virtual const char* name() const noexcept = 0;
};

// Every agent, full estimation on every frame, one after another on the
// calling thread: the simplest correct schedule, and the reference the
// others are checked against.
std::unique_ptr<Scheduler> make_sequential_scheduler(
    const std::vector<std::unique_ptr<AgentInstance>>& agents);

// Runs one agent's part of a frame (deliver messages, confidence check, and
// the full estimation when `run_full` says so) into `report`. Shared by
// every scheduler so they differ only in when and where this runs.
void run_agent_on_frame(AgentInstance& agent, const monocle_frame& frame,
                        const std::vector<Message>& messages, bool run_full,
                        AgentFrameReport& report) noexcept;

}  // namespace monocle

#endif
