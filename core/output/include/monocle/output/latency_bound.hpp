// The bound the live latency is judged against (issue 14, docs/performance.md):
// a frame waits at most one frame period for the run to take it (latest
// frame wins), then at most as long as the slowest agent's estimation.
#ifndef MONOCLE_OUTPUT_LATENCY_BOUND_HPP
#define MONOCLE_OUTPUT_LATENCY_BOUND_HPP

#include "monocle/output/run_summary.hpp"

#include <optional>
#include <vector>

namespace monocle {

// Frame period + the largest p99 of the agents' process() wall times (wall
// time: the latency is, and a call preempted on a loaded machine delays the
// decision as much as one that computes). The p99, as the latency it is set
// against; an agent that estimated fewer than 100 times has its slowest call
// as its p99, which is then often one of its first (its buffers being built).
// None without a frame period (a source with no nominal rate) or without an
// agent that estimated.
[[nodiscard]] std::optional<LatencyBound> latency_bound(std::optional<double> frame_period_ms,
                                                        const std::vector<AgentRunStats>& agents);

}  // namespace monocle

#endif
