#include "monocle/core/schedulers.hpp"

namespace monocle {

const char* to_string(ScheduleKind kind) noexcept {
  switch (kind) {
    case ScheduleKind::adaptive: return "adaptive";
    case ScheduleKind::all_threads: return "all-threads";
  }
  return "unknown";
}

std::unique_ptr<Scheduler> make_scheduler(ScheduleKind /*kind*/,
                                          const std::vector<std::unique_ptr<AgentInstance>>& agents,
                                          const HostSettings& /*settings*/) {
  // The adaptive and all-threads schedules arrive with the scheduler work;
  // until then every schedule runs every agent on every frame, in order.
  return make_sequential_scheduler(agents);
}

}  // namespace monocle
