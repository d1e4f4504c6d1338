#include "monocle/schedule/scheduler_factory.hpp"

#include "monocle/schedule/adaptive_scheduler.hpp"
#include "monocle/schedule/all_threads_scheduler.hpp"
#include "monocle/schedule/sequential_scheduler.hpp"

#include <monocle/ontology/schedule_names.hpp>

namespace monocle {

const char* to_string(ScheduleKind kind) noexcept {
  return schedule_name(kind);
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
