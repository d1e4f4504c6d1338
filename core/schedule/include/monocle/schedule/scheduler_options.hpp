// How a scheduler paces frames: replay (wait for every agent) or realtime
// (latest frame wins, bounded wait, watchdog).
#ifndef MONOCLE_SCHEDULE_SCHEDULER_OPTIONS_HPP
#define MONOCLE_SCHEDULE_SCHEDULER_OPTIONS_HPP

#include <atomic>
#include <chrono>

namespace monocle {

struct SchedulerOptions {
  // Live sources and --realtime: latest frame wins. A busy agent skips
  // frames instead of queueing them, and run_frame waits at most
  // `frame_budget` for the agents it handed the frame to. Off (file
  // replays): run_frame waits for every agent, so decisions are repeatable.
  bool realtime = false;
  std::chrono::microseconds frame_budget{33'333};
  // Realtime only: an agent still inside one call after this long is
  // quarantined (the watchdog): it is never handed another frame, and the
  // rest of the run goes on without it. 0 = no watchdog.
  std::chrono::milliseconds watchdog{0};
  // Set when the run is to end (SIGINT, SIGTERM): a wait for the agents'
  // work ends within kStopPoll of it, leaving calls still running to finish
  // or be abandoned when the scheduler goes. nullptr: nothing asks.
  const std::atomic<bool>* stop = nullptr;
};

// How often a wait for agents' work looks at `stop` and at the deadlines.
inline constexpr std::chrono::milliseconds kStopPoll{50};
// How long work in flight may go on once the run is to end before it is
// abandoned (hang_guard.hpp): with kStopPoll, a stop is honoured within a
// second however stuck an agent is.
inline constexpr std::chrono::milliseconds kStopGrace{500};
// The last moment a scheduler that is settling gives abandoned calls to come
// back (a slow call, not a hung one): one that has returned no longer pins
// its thread, agent and session in memory.
inline constexpr std::chrono::milliseconds kAbandonedGrace{200};

// The budget of one frame at `fps` (the source's nominal rate; 0 = unknown,
// then 30 fps is assumed).
[[nodiscard]] std::chrono::microseconds frame_budget_for(double fps) noexcept;

// The watchdog limit for a frame budget: 30 frames' time, at least one second.
[[nodiscard]] std::chrono::milliseconds watchdog_for(
    std::chrono::microseconds frame_budget) noexcept;

}  // namespace monocle

#endif
