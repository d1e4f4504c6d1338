#include "monocle/schedule/scheduler_factory.hpp"

#include "monocle/schedule/adaptive_scheduler.hpp"
#include "monocle/schedule/all_threads_scheduler.hpp"
#include "monocle/schedule/sequential_scheduler.hpp"

namespace monocle {

const char* to_string(ScheduleKind kind) noexcept {
  switch (kind) {
    case ScheduleKind::adaptive:
      return "adaptive";
    case ScheduleKind::all_threads:
      return "all-threads";
    case ScheduleKind::sequential:
      return "sequential";
  }
  return "unknown";
}

std::unique_ptr<Scheduler> make_scheduler(ScheduleKind kind,
                                          const std::vector<std::unique_ptr<AgentInstance>>& agents,
                                          const HostSettings& settings,
                                          const SchedulerOptions& options) {
  switch (kind) {
    case ScheduleKind::all_threads:
      return make_all_threads_scheduler(agents, options);
    case ScheduleKind::sequential:
      return make_sequential_scheduler(agents);
    case ScheduleKind::adaptive:
      break;
  }
  return std::make_unique<AdaptiveScheduler>(agents, settings.threads, options);
}

}  // namespace monocle
