// `obstacle` by the frame's danger rule (plugins/common/danger_rule.hpp):
// sooner than danger.ttc_s, or, when the frame's speed is known, nearer than
// danger.distance_m with distance = speed x TTC, which is then reported too.
#include "flow_harness.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace monocle::test {
namespace {

constexpr double kSpeedMps = 1.0;  // approach_sequence's default

TEST(OpticalFlowDangerRule, TtcRuleComesFromTheFrame) {
  // From 3 m at 1 m/s: TTC falls from 3 s to 1 s; with danger.ttc_s = 2.5
  // the obstacle starts about 0.5 s in, not at 2 s as without a rule.
  const FlowContext context{monocle_danger{sizeof(monocle_danger), 0.1, 2.5}, std::nullopt,
                            std::nullopt, std::nullopt};
  const auto estimates = estimates_of(run_flow(approach_sequence({}), FlowParams{}, 1, context));
  for (const FlowStep& step : estimates) {
    SCOPED_TRACE("frame " + std::to_string(step.frame));
    EXPECT_EQ(step.result.has_distance, 0);  // no speed, no distance
    if (step.true_ttc_s < 2.5 * 0.9) {
      EXPECT_NE(step.result.obstacle, 0);
    }
    if (step.true_ttc_s > 2.5 * 1.1) {
      EXPECT_EQ(step.result.obstacle, 0);
    }
  }
}

TEST(OpticalFlowDangerRule, KnownSpeedGivesDistanceAndTheDistanceRule) {
  // No TTC rule (ttc_s 0), obstacle nearer than 1.5 m: with the speed known,
  // distance = speed x TTC decides.
  const FlowContext context{monocle_danger{sizeof(monocle_danger), 1.5, 0.0}, kSpeedMps,
                            std::nullopt, std::nullopt};
  const auto estimates = estimates_of(run_flow(approach_sequence({}), FlowParams{}, 1, context));
  ASSERT_GE(estimates.size(), 30U);
  for (const FlowStep& step : estimates) {
    SCOPED_TRACE("frame " + std::to_string(step.frame));
    const double true_distance = step.true_ttc_s * kSpeedMps;
    ASSERT_NE(step.result.has_distance, 0);
    EXPECT_NEAR(step.result.distance_m, true_distance, 0.1 * true_distance);
    if (true_distance < 1.5 * 0.9) {
      EXPECT_NE(step.result.obstacle, 0);
    }
    if (true_distance > 1.5 * 1.1) {
      EXPECT_EQ(step.result.obstacle, 0);
    }
  }
}

TEST(OpticalFlowDangerRule, WithoutSpeedOrTtcRuleNothingIsAnObstacle) {
  const FlowContext context{monocle_danger{sizeof(monocle_danger), 1.5, 0.0}, std::nullopt,
                            std::nullopt, std::nullopt};
  const auto estimates = estimates_of(run_flow(approach_sequence({}), FlowParams{}, 1, context));
  for (const FlowStep& step : estimates) {
    EXPECT_EQ(step.result.obstacle, 0);
    EXPECT_NE(step.result.has_ttc, 0);  // the TTC is still reported
  }
}

}  // namespace
}  // namespace monocle::test
