// The paper's baseline: every agent runs its full estimation on every frame,
// each in its own dedicated thread, the frame joined before the next starts.
#ifndef MONOCLE_SCHEDULE_ALL_THREADS_SCHEDULER_HPP
#define MONOCLE_SCHEDULE_ALL_THREADS_SCHEDULER_HPP

#include "monocle/agent/agent_instance.hpp"
#include "monocle/schedule/scheduler.hpp"
#include "monocle/schedule/scheduler_options.hpp"

#include <memory>
#include <vector>

namespace monocle {

std::unique_ptr<Scheduler> make_all_threads_scheduler(
    const std::vector<std::unique_ptr<AgentInstance>>& agents,
    const SchedulerOptions& options = {});

}  // namespace monocle

#endif
