#include "monocle/core/schedulers.hpp"

#include <algorithm>

#include "monocle/core/adaptive_scheduler.hpp"
#include "monocle/core/all_threads_scheduler.hpp"

#include <cmath>

namespace monocle {

const char* to_string(ScheduleKind kind) noexcept {
  switch (kind) {
    case ScheduleKind::adaptive:
      return "adaptive";
    case ScheduleKind::all_threads:
      return "all-threads";
  }
  return "unknown";
}

std::chrono::microseconds frame_budget_for(double fps) noexcept {
  const double rate = (std::isfinite(fps) && fps > 0.0) ? fps : 30.0;
  return std::chrono::microseconds(static_cast<int64_t>(std::llround(1e6 / rate)));
}

std::chrono::milliseconds watchdog_for(std::chrono::microseconds frame_budget) noexcept {
  const auto thirty_frames =
      std::chrono::duration_cast<std::chrono::milliseconds>(frame_budget * 30);
  return std::max(std::chrono::milliseconds(1000), thirty_frames);
}

std::unique_ptr<Scheduler> make_scheduler(ScheduleKind kind,
                                          const std::vector<std::unique_ptr<AgentInstance>>& agents,
                                          const HostSettings& settings,
                                          const SchedulerOptions& options) {
  switch (kind) {
    case ScheduleKind::all_threads:
      return make_all_threads_scheduler(agents);
    case ScheduleKind::adaptive:
      break;
  }
  return std::make_unique<AdaptiveScheduler>(agents, settings.threads, options);
}

}  // namespace monocle
