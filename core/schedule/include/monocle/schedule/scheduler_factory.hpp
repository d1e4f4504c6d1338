// Picks the scheduler the ontology (or --schedule) names.
#ifndef MONOCLE_SCHEDULE_SCHEDULER_FACTORY_HPP
#define MONOCLE_SCHEDULE_SCHEDULER_FACTORY_HPP

#include "monocle/agent/agent_instance.hpp"
#include "monocle/ontology/ontology.hpp"
#include "monocle/schedule/scheduler.hpp"
#include "monocle/schedule/scheduler_options.hpp"

#include <memory>
#include <vector>

namespace monocle {

std::unique_ptr<Scheduler> make_scheduler(ScheduleKind kind,
                                          const std::vector<std::unique_ptr<AgentInstance>>& agents,
                                          const HostSettings& settings,
                                          const SchedulerOptions& options = {});

const char* to_string(ScheduleKind kind) noexcept;

}  // namespace monocle

#endif
