// The freshness rule at the moment of deciding: a frame's decision rests on
// a carried result only when the urgency rule lets that result stand
// (schedule/urgency.hpp). Otherwise the session has the scheduler recompute
// it on this frame and decides again, so an agent that won on a result it
// computed frames ago, because the others' answers dropped this frame, is
// asked again before its answer is taken.
#ifndef MONOCLE_RUN_FRESH_DECISION_HPP
#define MONOCLE_RUN_FRESH_DECISION_HPP

#include "monocle/agent/agent_instance.hpp"
#include "monocle/decide/arbiter.hpp"
#include "monocle/schedule/scheduler.hpp"

#include <memory>
#include <vector>

namespace monocle {

// [host-main] Decides `frame` from `reports` (after scheduler.run_frame on
// it), refreshing through the scheduler what the rule asks; `live`: the
// frame's time is spent (a live source), nothing is refreshed and a carried
// result that decides says "live". `agents` parallel to `reports`.
[[nodiscard]] Decision decide_fresh_enough(
    Arbiter& arbiter, Scheduler& scheduler,
    const std::vector<std::unique_ptr<AgentInstance>>& agents, const monocle_frame& frame,
    std::vector<AgentFrameReport>& reports, bool live);

}  // namespace monocle

#endif
