// The bound the live latency is judged against (output/latency_bound.hpp):
// one frame period plus the slowest agent's estimation, the largest p99 of
// the agents' process() wall times, and how the summary carries it.
#include "monocle/output/latency_bound.hpp"
#include "monocle/output/latency_record.hpp"
#include "monocle/output/run_summary.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using monocle::AgentRunStats;
using monocle::LatencyRecord;

// An agent whose process() took `calls` wall times, in milliseconds.
AgentRunStats agent(const std::string& id, const std::vector<double>& calls) {
  LatencyRecord record;
  for (const double ms : calls) record.add_ms(ms);
  AgentRunStats stats;
  stats.id = id;
  stats.process_wall = record.summary();
  return stats;
}

TEST(LatencyBound, IsTheFramePeriodPlusTheLargestP99OfTheAgentsEstimations) {
  // b's p99 over 100 calls is its 99th value, 9 ms: its one 50 ms call (the
  // first, cold one) is its maximum, not its p99.
  std::vector<double> b_calls(98, 2.0);
  b_calls.push_back(9.0);
  b_calls.insert(b_calls.begin(), 50.0);
  const auto bound = monocle::latency_bound(
      1000.0 / 30.0,
      {agent("a", std::vector<double>(100, 4.0)), agent("b", b_calls), agent("idle", {})});
  ASSERT_TRUE(bound.has_value());
  EXPECT_EQ(bound->slowest_agent, "b");
  EXPECT_DOUBLE_EQ(bound->slowest_estimation_ms, 9.0);
  EXPECT_NEAR(bound->bound_ms, 1000.0 / 30.0 + 9.0, 1e-9);
}

TEST(LatencyBound, TheSteadyP99LeavesTheFirstDecisionOut) {
  LatencyRecord record;
  record.add_ms(130.0);  // every agent's first call
  for (int i = 0; i < 40; ++i) record.add_ms(10.0 + i % 3);
  const auto latency = record.summary();
  ASSERT_TRUE(latency.has_value());
  EXPECT_DOUBLE_EQ(latency->p99_ms, 130.0);  // 41 decisions: the p99 is the slowest
  EXPECT_DOUBLE_EQ(latency->steady_p99_ms, 12.0);
  LatencyRecord one;
  one.add_ms(5.0);
  EXPECT_DOUBLE_EQ(one.summary()->steady_p99_ms, 5.0);
}

TEST(LatencyBound, NoneWithoutAFrameRateOrWithoutAnEstimation) {
  EXPECT_FALSE(monocle::latency_bound(std::nullopt, {agent("a", {4.0})}).has_value());
  EXPECT_FALSE(monocle::latency_bound(33.3, {agent("idle", {})}).has_value());
  EXPECT_FALSE(monocle::latency_bound(33.3, {}).has_value());
}

TEST(LatencyBound, TheSummaryCarriesItBesideTheAgentsWallTimes) {
  monocle::RunSummary summary;
  summary.agents = {agent("a", {3.0, 5.0}), agent("idle", {})};
  summary.frame_period_ms = 10.0;
  summary.latency_bound = monocle::latency_bound(summary.frame_period_ms, summary.agents);
  const nlohmann::json json = monocle::to_json(summary);
  EXPECT_DOUBLE_EQ(json.at("frame_period_ms").get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(json.at("latency_bound_ms").get<double>(), 15.0);
  EXPECT_EQ(json.at("slowest_estimation").at("agent"), "a");
  EXPECT_DOUBLE_EQ(json.at("slowest_estimation").at("p99_ms").get<double>(), 5.0);
  const nlohmann::json& wall = json.at("agents").at(0).at("process_wall_ms");
  EXPECT_EQ(wall.at("calls"), 2);
  EXPECT_DOUBLE_EQ(wall.at("max").get<double>(), 5.0);
  EXPECT_TRUE(json.at("agents").at(1).at("process_wall_ms").is_null());
  EXPECT_NE(monocle::to_text(summary).find("latency bound: frame period 10.0 ms + slowest "
                                           "estimation 5.0 ms (a, p99) = 15.0 ms"),
            std::string::npos)
      << monocle::to_text(summary);

  // Without a rate there is nothing to bound: the fields say null.
  summary.frame_period_ms.reset();
  summary.latency_bound.reset();
  const nlohmann::json unbounded = monocle::to_json(summary);
  EXPECT_TRUE(unbounded.at("frame_period_ms").is_null());
  EXPECT_TRUE(unbounded.at("latency_bound_ms").is_null());
  EXPECT_TRUE(unbounded.at("slowest_estimation").is_null());
}

}  // namespace
