// Every agent, full estimation on every frame, one after another on the
// calling thread: the simplest correct schedule, and the reference the
// others are checked against.
#ifndef MONOCLE_SCHEDULE_SEQUENTIAL_SCHEDULER_HPP
#define MONOCLE_SCHEDULE_SEQUENTIAL_SCHEDULER_HPP

#include "monocle/agent/agent_instance.hpp"
#include "monocle/schedule/scheduler.hpp"

#include <memory>
#include <vector>

namespace monocle {

std::unique_ptr<Scheduler> make_sequential_scheduler(
    const std::vector<std::unique_ptr<AgentInstance>>& agents);

}  // namespace monocle

#endif
