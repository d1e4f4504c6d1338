// Runs the agents on each frame. Implementations decide which agents run
// their full estimation and on which threads; every one of them runs an
// agent's part of a frame through the same step (agent_step.hpp), fills one
// report per agent and returns only when the frame's work is done (or, on
// live sources, its time is up), so file replays give the same decisions
// for the same input and config.
#ifndef MONOCLE_SCHEDULE_SCHEDULER_HPP
#define MONOCLE_SCHEDULE_SCHEDULER_HPP

#include "monocle/agent/agent_report.hpp"
#include "monocle/messages/message_space.hpp"

#include <monocle/agent_abi.h>

#include <cstddef>
#include <cstdint>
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
  // [host-main] After run_frame() on `frame` (still valid): runs agent
  // `index`'s full estimation on it again and updates reports[index], when
  // the schedule can. The session calls it when the frame's decision would
  // rest on a carried result the urgency rule does not allow (urgency.hpp).
  // Replays of the adaptive schedule can; the other schedules estimate every
  // agent every frame, and a live source's frame has no time left. Returns
  // whether a fresh result is now in reports[index].
  virtual bool refresh(size_t /*index*/, const monocle_frame& /*frame*/,
                       std::vector<AgentFrameReport>& /*reports*/) {
    return false;
  }
  [[nodiscard]] virtual const char* name() const noexcept = 0;
  // [host-main] Waits for every agent's work in flight to end: what
  // overruns its deadline, or goes on for half a second after `stop` was
  // set, is abandoned (the agent quarantined); abandoned calls then get
  // kAbandonedGrace to come back. Afterwards no thread of the scheduler is
  // inside an agent but abandoned calls still running.
  virtual void settle() noexcept {}
  // [host-main] Abandoned calls into agents in this process that are still
  // running (hang_guard.hpp): their thread, the agent and what it was
  // handed must outlive the scheduler, so its owner must not destroy them.
  [[nodiscard]] virtual uint64_t abandoned_calls() const noexcept { return 0; }
  // [host-main] Calls abandoned so far, come back or not (an agent is
  // abandoned at most once). When it grows during run_frame(), the abandoned
  // call may still read that frame, its pixels and its messages: their owner
  // keeps them for the rest of the process and hands later frames in new
  // storage (the session does). The scheduler keeps its own view of the
  // messages the same way.
  [[nodiscard]] virtual uint64_t abandonments() const noexcept { return 0; }
};

}  // namespace monocle

#endif
