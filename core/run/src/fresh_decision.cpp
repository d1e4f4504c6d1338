#include "fresh_decision.hpp"

#include "monocle/schedule/urgency.hpp"

#include <algorithm>

namespace monocle {
namespace {

// The report the decision was taken from, if any.
std::optional<size_t> chosen_index(const Decision& decision,
                                   const std::vector<AgentFrameReport>& reports) {
  if (!decision.agent.has_value()) return std::nullopt;
  const auto found = std::find_if(reports.begin(), reports.end(), [&](const auto& report) {
    return report.agent_id == *decision.agent;
  });
  if (found == reports.end()) return std::nullopt;
  return static_cast<size_t>(found - reports.begin());
}

}  // namespace

Decision decide_fresh_enough(Arbiter& arbiter, Scheduler& scheduler,
                             const std::vector<std::unique_ptr<AgentInstance>>& agents,
                             const monocle_frame& frame, std::vector<AgentFrameReport>& reports,
                             bool live) {
  Decision decision = arbiter.decide(frame.sequence, reports);
  // Each pass refreshes another agent (a refreshed result is fresh), so at
  // most one pass per agent.
  for (size_t pass = 0; pass < reports.size(); ++pass) {
    const std::optional<size_t> index = chosen_index(decision, reports);
    if (!index.has_value() || decision.result_age == 0) return decision;
    const CarryVerdict verdict =
        judge_carry(reports[*index], frame, agents.at(*index)->max_period());
    if (verdict == CarryVerdict::calm) {
      decision.carried = carry_verdict_text(verdict);
      return decision;
    }
    if (live) {
      decision.carried = "live";
      return decision;
    }
    if (!scheduler.refresh(*index, frame, reports)) {
      decision.carried = reports[*index].error.empty() ? "not refreshable" : "refresh failed";
      return decision;
    }
    arbiter.undo_last();
    decision = arbiter.decide(frame.sequence, reports);
  }
  return decision;
}

}  // namespace monocle
