// What the schedulers do about an agent in this process whose frame's work
// does not return: a thread cannot be stopped from outside, so past the
// work's deadline (call_deadline.hpp) the agent is quarantined and the call
// left running, abandoned: the scheduler never hands that agent anything
// again, and everything the call can touch (its thread, the agent, the
// session) is kept alive, never destroyed under it, until the call comes
// back (a slow call, not a hung one) or the process ends.
// The run goes on with the other agents and finishes; the host then exits
// without running destructors (app/main.cpp) so that exit cannot pull code
// or data from under the stuck thread.
#ifndef MONOCLE_SCHEDULE_HANG_GUARD_HPP
#define MONOCLE_SCHEDULE_HANG_GUARD_HPP

#include "monocle/agent/agent_instance.hpp"

#include <chrono>
#include <cstdint>
#include <deque>
#include <new>
#include <utility>

namespace monocle {

// [any thread] Calls abandoned in this process so far, by every scheduler.
[[nodiscard]] uint64_t abandoned_calls_in_process() noexcept;

// [host-main] Quarantines `agent`, whose work on frame `frame` has run for
// `running` (past `deadline`, or past the scheduler's watchdog: `why`), and
// counts the call as abandoned.
void abandon_call(AgentInstance& agent, const char* why, std::chrono::milliseconds running,
                  std::chrono::milliseconds deadline, uint64_t frame) noexcept;

// [host-main] Storage an abandoned call may still read, kept for the life of
// its owner (which is itself kept while the call runs): retire() moves the
// contents here, where they never move again, and leaves `live` empty for
// the next frame. Abandonments are rare (each agent at most once), so this
// stays small.
template <typename Storage>
class RetiredStorage {
 public:
  void retire(Storage& live) noexcept {
    try {
      kept_.push_back(std::move(live));
    } catch (...) {
      // No memory for the deque node: leak the contents rather than free
      // them under the call.
      (void)new (std::nothrow) Storage(std::move(live));  // NOLINT(cppcoreguidelines-owning-memory)
    }
    live = Storage{};
  }

 private:
  std::deque<Storage> kept_;  // a deque never moves its elements
};

}  // namespace monocle

#endif
