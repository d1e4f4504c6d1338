// One meaning for "obstacle" (core/agent/danger_rule.hpp): the host judges
// every result that carries a distance or a TTC by the ontology's danger
// rule, whatever the agent set.
#include <monocle/agent/danger_rule.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

monocle_danger rule(double distance_m, double ttc_s) {
  monocle_danger danger{};
  danger.struct_size = sizeof(danger);
  danger.distance_m = distance_m;
  danger.ttc_s = ttc_s;
  return danger;
}

monocle_result result_with(bool agent_says_obstacle) {
  monocle_result result{};
  result.struct_size = sizeof(result);
  result.obstacle = agent_says_obstacle ? 1 : 0;
  return result;
}

TEST(DangerRule, NearerThanTheDistanceIsAnObstacleWhateverTheAgentSaid) {
  monocle_result result = result_with(false);
  result.has_distance = 1;
  result.distance_m = 0.8;
  monocle::apply_danger_rule(rule(1.0, 2.0), result);
  EXPECT_EQ(result.obstacle, 1);
  result.distance_m = 4.5;  // a plain wall far away: clear, though the agent said obstacle
  result.obstacle = 1;
  monocle::apply_danger_rule(rule(1.0, 2.0), result);
  EXPECT_EQ(result.obstacle, 0);
}

TEST(DangerRule, SoonerThanTheTtcIsAnObstacleUnlessTheRuleHasNoTtc) {
  monocle_result result = result_with(false);
  result.has_ttc = 1;
  result.ttc_s = 1.5;
  monocle::apply_danger_rule(rule(1.0, 2.0), result);
  EXPECT_EQ(result.obstacle, 1);
  monocle::apply_danger_rule(rule(1.0, 0.0), result);  // ttc_s 0: distance only
  EXPECT_EQ(result.obstacle, 0);
  result.ttc_s = -1.0;  // moving away
  monocle::apply_danger_rule(rule(1.0, 2.0), result);
  EXPECT_EQ(result.obstacle, 0);
  result.ttc_s = std::numeric_limits<double>::infinity();  // not approaching
  monocle::apply_danger_rule(rule(1.0, 2.0), result);
  EXPECT_EQ(result.obstacle, 0);
}

TEST(DangerRule, ResultWithoutAMeasureKeepsTheAgentsFlag) {
  monocle_result result = result_with(true);
  monocle::apply_danger_rule(rule(1.0, 2.0), result);
  EXPECT_EQ(result.obstacle, 1);
  result.has_ttc = 1;
  result.ttc_s = std::numeric_limits<double>::quiet_NaN();  // "no TTC" in the SDK
  EXPECT_FALSE(monocle::has_measure(result));
  monocle::apply_danger_rule(rule(1.0, 2.0), result);
  EXPECT_EQ(result.obstacle, 1);
}

}  // namespace
