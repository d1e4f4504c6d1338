#include "fresh_decision.hpp"

#include "monocle/schedule/urgency.hpp"

#include <algorithm>
#include <cmath>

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

// A carried result the fused decision turns on besides the one it is named
// after: an agent pulling towards the decided answer so hard that without
// it the answer would flip. The first such result that is carried and not
// calm, if any. (A ranking arbiter's decision rests on the named result
// alone: it has no contributions.)
std::optional<size_t> stale_pivot(const Decision& decision,
                                  const std::vector<AgentFrameReport>& reports,
                                  const std::vector<std::unique_ptr<AgentInstance>>& agents,
                                  const monocle_frame& frame) {
  if (!decision.obstacle_probability.has_value()) return std::nullopt;
  const double p = std::clamp(*decision.obstacle_probability, 1e-12, 1.0 - 1e-12);
  const double log_odds = std::log(p / (1.0 - p));
  for (const AgentContribution& contribution : decision.contributions) {
    if ((contribution.log_odds > 0.0) != decision.obstacle) continue;             // pulls against
    if ((log_odds - contribution.log_odds > 0.0) == decision.obstacle) continue;  // not pivotal
    const auto found = std::find_if(reports.begin(), reports.end(), [&](const auto& report) {
      return report.agent_id == contribution.agent;
    });
    if (found == reports.end() || found->age(frame.sequence) == 0) continue;
    const auto index = static_cast<size_t>(found - reports.begin());
    if (judge_carry(*found, frame, agents.at(index)->max_period()) != CarryVerdict::calm) {
      return index;
    }
  }
  return std::nullopt;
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
    const std::optional<size_t> named = chosen_index(decision, reports);
    if (!named.has_value()) return decision;
    // `carried` speaks of the named result only; a pivot's age is on its
    // own report in the line.
    const bool named_carried = decision.result_age > 0;
    std::optional<size_t> stale;
    if (named_carried && judge_carry(reports[*named], frame, agents.at(*named)->max_period()) !=
                             CarryVerdict::calm) {
      stale = named;
    } else {
      stale = stale_pivot(decision, reports, agents, frame);
    }
    // What `carried` says when the decision stands as it is: the named
    // result was calm unless it is the stale one, and then `stopped` says
    // what kept it from being refreshed.
    const auto explain = [&](const char* stopped) {
      if (named_carried) {
        decision.carried = stale == named ? stopped : carry_verdict_text(CarryVerdict::calm);
      }
    };
    if (!stale.has_value()) {
      explain(nullptr);
      return decision;
    }
    if (live) {
      explain("live");
      return decision;
    }
    if (!scheduler.refresh(*stale, frame, reports)) {
      explain(reports[*stale].error.empty() ? "not refreshable" : "refresh failed");
      return decision;
    }
    arbiter.undo_last();
    decision = arbiter.decide(frame.sequence, reports);
  }
  return decision;
}

}  // namespace monocle
