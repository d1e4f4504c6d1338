// How long one call into an agent may take before the host calls it a hang:
// the one rule for calls into a runner (isolation: process, where a hang
// restarts the runner) and for a frame's work of an agent in this process
// (where it cannot be stopped: the agent is quarantined and the call left
// to itself). Judged from the frame period and the slowest such call so far,
// so a slow agent on a slow clip is not mistaken for a hung one.
#ifndef MONOCLE_AGENT_CALL_DEADLINE_HPP
#define MONOCLE_AGENT_CALL_DEADLINE_HPP

#include <chrono>
#include <optional>

namespace monocle {

class CallDeadline {
 public:
  // 20 frame periods or 20 times the slowest call seen so far, whichever is
  // longer, kept within [floor, 10 s]; 10 s until a call has returned.
  // The floor is 1 s for runners (a busy machine must not look like a hang)
  // and longer for in-process work, whose hang cannot be undone by a restart.
  explicit CallDeadline(std::chrono::milliseconds floor = kRunnerFloor) noexcept : floor_(floor) {}

  static constexpr std::chrono::milliseconds kRunnerFloor{1000};
  static constexpr std::chrono::milliseconds kInProcessFloor{5000};
  static constexpr std::chrono::milliseconds kCeiling{10000};
  // 20 periods stay below the 30 after which the adaptive scheduler's
  // watchdog (--realtime, live sources) quarantines a stuck agent, so the
  // deadline, which may restart a runner, comes first.
  static constexpr double kPeriodsPerDeadline = 20.0;
  static constexpr double kCostsPerDeadline = 20.0;

  // [one thread: the caller's] The deadline of the next call. `period_s`:
  // the frame period, when known.
  [[nodiscard]] std::chrono::milliseconds deadline(std::optional<double> period_s) const noexcept;
  // [same thread] A call returned after `wall_ms`. The first one after
  // start() warms the callee up (lazy binding, page-ins, first allocations)
  // and can be many times slower on a busy machine: it only tells that the
  // call exists, so that later deadlines leave the ceiling.
  void record(double wall_ms) noexcept;
  // [same thread] The callee starts afresh (a restarted runner): its next
  // call is a warm-up again.
  void restarted() noexcept { warm_ = false; }

 private:
  std::chrono::milliseconds floor_;
  double slowest_ms_ = -1.0;
  bool warm_ = false;
};

}  // namespace monocle

#endif
