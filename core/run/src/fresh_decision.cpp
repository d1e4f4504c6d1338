#include "fresh_decision.hpp"

#include "monocle/schedule/urgency.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace monocle {
namespace {

// The report of agent `id`, if any.
std::optional<size_t> report_of(const std::string& id,
                                const std::vector<AgentFrameReport>& reports) {
  const auto found = std::find_if(reports.begin(), reports.end(),
                                  [&](const auto& report) { return report.agent_id == id; });
  if (found == reports.end()) return std::nullopt;
  return static_cast<size_t>(found - reports.begin());
}

// Whether report `index`'s carried result may stand on `frame`.
bool calm(size_t index, const std::vector<AgentFrameReport>& reports,
          const std::vector<std::unique_ptr<AgentInstance>>& agents, const monocle_frame& frame) {
  return judge_carry(reports[index], frame, agents.at(index)->max_period()) == CarryVerdict::calm;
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
    const std::optional<size_t> index = report_of(contribution.agent, reports);
    if (!index.has_value() || reports[*index].age(frame.sequence) == 0) continue;
    if (!calm(*index, reports, agents, frame)) return index;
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
    if (!decision.agent.has_value()) return decision;
    const std::optional<size_t> named = report_of(*decision.agent, reports);
    if (!named.has_value()) return decision;
    // `carried` speaks of the named result only; a pivot's age is on its
    // own report in the line.
    const bool named_carried = decision.result_age > 0;
    std::optional<size_t> stale;
    if (named_carried && !calm(*named, reports, agents, frame)) {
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
