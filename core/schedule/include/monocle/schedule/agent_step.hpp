// One agent's part of one frame, the same for every scheduler: deliver its
// messages, run its cheap confidence check, run its full estimation when the
// scheduler's rule says so, and account the CPU of each call into its
// report. Schedulers differ only in when and on which thread this runs, and
// in their EstimationRule.
#ifndef MONOCLE_SCHEDULE_AGENT_STEP_HPP
#define MONOCLE_SCHEDULE_AGENT_STEP_HPP

#include "monocle/agent/agent_instance.hpp"
#include "monocle/agent/agent_report.hpp"
#include "monocle/messages/message_space.hpp"

#include <span>
#include <vector>

namespace monocle {

// Decides, once the agent's confidence check has succeeded, whether its full
// estimation runs this frame. Called only from the agent's own thread or
// strand, so an implementation may keep per-agent state without locking.
class EstimationRule {
 public:
  EstimationRule() = default;
  EstimationRule(const EstimationRule&) = delete;
  EstimationRule& operator=(const EstimationRule&) = delete;
  EstimationRule(EstimationRule&&) = delete;
  EstimationRule& operator=(EstimationRule&&) = delete;
  virtual ~EstimationRule() = default;

  // [agent thread] `report` holds this frame's scene judgement
  // (gate_confidence) and the result carried so far; `messages` are the ones
  // delivered this frame.
  [[nodiscard]] virtual bool due(const AgentInstance& agent, const monocle_frame& frame,
                                 const AgentFrameReport& report,
                                 std::span<const Message* const> messages) = 0;
  // [agent thread] The full estimation was attempted this frame.
  virtual void estimated() noexcept {}
  // [agent thread] Frames between full estimations at this moment, reported.
  [[nodiscard]] virtual int period() const noexcept { return 1; }
};

// The rule of the sequential and all-threads schedules: every frame. Stateless,
// so one instance serves every agent on every thread.
[[nodiscard]] EstimationRule& every_frame_rule() noexcept;

// The order every scheduler delivers a frame's messages in: by sender, and
// in posting order within one sender. Agents post from their own threads, so
// the order they land in the message space differs from run to run; sorting
// makes what each agent receives, and so its decisions, repeatable.
// `ordered` is reused across frames (no allocation once it has grown).
void order_for_delivery(const std::vector<Message>& messages, std::vector<const Message*>& ordered);

// Whether `agent` should see `message` (addressed to it or broadcast, and
// not its own).
[[nodiscard]] bool is_for(const AgentInstance& agent, const Message& message) noexcept;

// [agent thread] The step. Never throws: a failure of the host's own work
// (out of memory while copying an error text) counts as a failed frame for
// this agent, so a thread-pool handler running it cannot terminate the
// process. `messages` in delivery order; those not for the agent are skipped.
void run_agent_step(AgentInstance& agent, const monocle_frame& frame,
                    std::span<const Message* const> messages, EstimationRule& rule,
                    AgentFrameReport& report) noexcept;

// [agent thread] The full estimation alone, on a frame whose step has run
// without it: the host found that this frame's decision would rest on the
// agent's carried result and the urgency rule (urgency.hpp) does not allow
// that. Never throws, like run_agent_step.
void refresh_agent_step(AgentInstance& agent, const monocle_frame& frame, EstimationRule& rule,
                        AgentFrameReport& report) noexcept;

// The report of an agent that did nothing this frame (busy elsewhere, or
// quarantined): this frame's figures zero, its last result and scene
// judgement carried forward.
void carry_forward(const AgentInstance& agent, AgentFrameReport& report) noexcept;

}  // namespace monocle

#endif
