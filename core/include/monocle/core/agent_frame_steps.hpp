// The steps of one agent's part of a frame, for schedulers that decide
// between them (whether the full estimation runs, and on which thread).
// run_agent_on_frame (scheduler.hpp) is these steps in order.
//
// None of these catch: a scheduler running them on a worker thread wraps
// them in its own catch-all, so a failure (out of memory while copying an
// error text) cannot terminate the process from a thread-pool handler.
#ifndef MONOCLE_CORE_AGENT_FRAME_STEPS_HPP
#define MONOCLE_CORE_AGENT_FRAME_STEPS_HPP

#include "agent_instance.hpp"
#include "frame_report.hpp"
#include "message_space.hpp"

#include <span>
#include <vector>

namespace monocle {

// The order every scheduler delivers a frame's messages in: by sender, and
// in posting order within one sender. Agents post from their own threads, so
// the order they land in the message space differs from run to run; sorting
// makes what each agent receives, and so its decisions, repeatable.
// `ordered` is reused across frames (no allocation once it has grown).
void order_for_delivery(const std::vector<Message>& messages, std::vector<const Message*>& ordered);

// Whether `agent` should see `message` (addressed to it or broadcast, and
// not its own).
[[nodiscard]] bool is_for(const AgentInstance& agent, const Message& message) noexcept;

// Starts `report` for a new frame: clears this frame's fields and keeps the
// carried result. Returns false if the agent is quarantined (nothing to run).
bool begin_agent_frame(const AgentInstance& agent, AgentFrameReport& report) noexcept;

void deliver_messages(AgentInstance& agent, std::span<const Message* const> messages);

// The cheap confidence check into `report`. Returns whether it succeeded.
bool check_confidence(AgentInstance& agent, const monocle_frame& frame, AgentFrameReport& report);

// The full estimation into `report`: a fresh result on success, the error
// (and the previous result kept) on failure.
void run_estimation(AgentInstance& agent, const monocle_frame& frame, AgentFrameReport& report);

// What a scheduler records when a step threw (it is already contained):
// the frame counts as failed for that agent.
void record_step_failure(AgentFrameReport& report) noexcept;

}  // namespace monocle

#endif
