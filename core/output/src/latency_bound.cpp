#include "monocle/output/latency_bound.hpp"

namespace monocle {

std::optional<LatencyBound> latency_bound(std::optional<double> frame_period_ms,
                                          const std::vector<AgentRunStats>& agents) {
  if (!frame_period_ms.has_value()) return std::nullopt;
  std::optional<LatencyBound> bound;
  for (const AgentRunStats& agent : agents) {
    if (!agent.process_wall.has_value()) continue;
    const double estimation = agent.process_wall->p99_ms;
    if (bound.has_value() && estimation <= bound->slowest_estimation_ms) continue;
    bound = LatencyBound{agent.id, estimation, *frame_period_ms + estimation};
  }
  return bound;
}

}  // namespace monocle
