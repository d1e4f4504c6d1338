// Picks the scheduler the ontology (or --schedule) names.
#ifndef MONOCLE_CORE_SCHEDULERS_HPP
#define MONOCLE_CORE_SCHEDULERS_HPP

#include "ontology.hpp"
#include "scheduler.hpp"

#include <memory>
#include <vector>

namespace monocle {

std::unique_ptr<Scheduler> make_scheduler(ScheduleKind kind,
                                          const std::vector<std::unique_ptr<AgentInstance>>& agents,
                                          const HostSettings& settings);

const char* to_string(ScheduleKind kind) noexcept;

}  // namespace monocle

#endif
