// The fused arbiter: calibrated obstacle probabilities combined in weighted
// log-odds, so agents that agree can outvote one that is sure and wrong.
#include <monocle/decide/fused_arbiter.hpp>
#include <monocle/decide/ranking_arbiter.hpp>

#include <gtest/gtest.h>

#include "agent_reports.hpp"

#include <cmath>
#include <string>

namespace {

using monocle::test::fresh_answer;
using monocle::test::identity_calibration;

TEST(FusedArbiter, TwoAgreeingHalfSureAgentsOutvoteOneSureAgentThatIsWrong) {
  const std::vector<monocle::AgentFrameReport> reports{
      fresh_answer("sure_but_wrong", 0.80F, false),  // log-odds of obstacle: -1.39
      fresh_answer("half_sure_a", 0.72F, true),      // +0.94
      fresh_answer("half_sure_b", 0.72F, true)};     // +0.94
  monocle::FusedArbiter fused(
      0.0, identity_calibration({"sure_but_wrong", "half_sure_a", "half_sure_b"}));
  const monocle::Decision decision = fused.decide(0, reports);
  ASSERT_TRUE(decision.known);
  EXPECT_TRUE(decision.obstacle);
  ASSERT_TRUE(decision.obstacle_probability.has_value());
  EXPECT_GT(*decision.obstacle_probability, 0.5);
  EXPECT_EQ(decision.arbiter, std::string("fused"));
  // It names an agent in favour, and says how each one pulled.
  ASSERT_TRUE(decision.agent.has_value());
  EXPECT_NE(*decision.agent, "sure_but_wrong");
  ASSERT_EQ(decision.contributions.size(), 3U);
  EXPECT_NEAR(decision.contributions[0].log_odds, std::log(0.2 / 0.8), 1e-4);
  EXPECT_NEAR(decision.contributions[1].log_odds, std::log(0.72 / 0.28), 1e-4);

  // The arbiter that picks one agent follows the sure one, and is wrong.
  monocle::MostConfidentArbiter most_confident(0.0);
  EXPECT_FALSE(most_confident.decide(0, reports).obstacle);
}

TEST(FusedArbiter, FittedWeightsAndBiasShiftTheBalance) {
  monocle::ConfidenceCalibration calibration =
      identity_calibration({"sure_but_wrong", "half_sure_a", "half_sure_b"});
  calibration.agents[0].fused_weight = 3.0;  // calibrate found it worth three of the others
  const std::vector<monocle::AgentFrameReport> reports{fresh_answer("sure_but_wrong", 0.80F, false),
                                                       fresh_answer("half_sure_a", 0.72F, true),
                                                       fresh_answer("half_sure_b", 0.72F, true)};
  monocle::FusedArbiter weighted(0.0, calibration);
  EXPECT_FALSE(weighted.decide(0, reports).obstacle);

  calibration.agents[0].fused_weight = 1.0;
  calibration.fused_bias = -1.0;  // obstacles are rare: the evidence must be stronger
  monocle::FusedArbiter biased(0.0, calibration);
  const monocle::Decision decision = biased.decide(0, reports);
  EXPECT_FALSE(decision.obstacle);
  EXPECT_NEAR(*decision.obstacle_probability,
              1.0 / (1.0 + std::exp(-(-1.0 + std::log(0.25) + 2.0 * std::log(0.72 / 0.28)))), 1e-3);
}

TEST(FusedArbiter, PerAnswerMapsTurnAConfidentAnswerThatIsOftenWrongIntoWeakEvidence) {
  monocle::ConfidenceCalibration calibration = identity_calibration({"alarmist", "steady"});
  // The alarmist's "obstacle" answers are right 40 % of the time, whatever it says.
  calibration.agents[0].any_answer.reset();
  calibration.agents[0].obstacle_answer = monocle::ConfidenceMap{
      monocle::CalibrationMethod::isotonic, {0.0, 1.0}, {0.4, 0.4}, 1.0, 0.0, 100};
  calibration.agents[0].clear_answer = monocle::ConfidenceMap{};
  monocle::FusedArbiter fused(0.0, calibration);
  const monocle::Decision decision =
      fused.decide(0, {fresh_answer("alarmist", 0.95F, true), fresh_answer("steady", 0.6F, false)});
  EXPECT_FALSE(decision.obstacle);
  ASSERT_EQ(decision.probability_right.size(), 2U);
  EXPECT_NEAR(decision.probability_right[0].value_or(-1), 0.4, 1e-9);
}

TEST(FusedArbiter, UnknownWithoutAnyAnswerAndIgnoresQuarantinedOrUnsureAgents) {
  monocle::FusedArbiter fused(0.0, identity_calibration({"a", "b"}));
  EXPECT_FALSE(fused.decide(0, {}).known);
  monocle::AgentFrameReport quarantined = fresh_answer("a", 0.99F, true);
  quarantined.quarantined = true;
  const monocle::Decision decision = fused.decide(1, {quarantined, fresh_answer("b", 0.01F, true)});
  EXPECT_FALSE(decision.known);
  EXPECT_FALSE(decision.obstacle);
  EXPECT_TRUE(decision.contributions.empty());
}

TEST(FusedArbiter, HysteresisHoldsTheAnswerNearOneHalf) {
  monocle::FusedArbiter fused(0.2, identity_calibration({"a"}));
  EXPECT_TRUE(fused.decide(0, {fresh_answer("a", 0.7F, true)}).obstacle);
  // 0.45 of obstacle is within 0.1 of one half: the answer stays.
  const monocle::Decision held = fused.decide(1, {fresh_answer("a", 0.55F, false)});
  EXPECT_TRUE(held.obstacle);
  EXPECT_TRUE(held.held_by_hysteresis);
  const monocle::Decision flipped = fused.decide(2, {fresh_answer("a", 0.7F, false)});
  EXPECT_FALSE(flipped.obstacle);
  EXPECT_FALSE(flipped.held_by_hysteresis);
}

TEST(FusedArbiter, DistanceAndTtcComeFromTheAgentsInFavour) {
  monocle::AgentFrameReport against = fresh_answer("against", 0.6F, false);
  against.result.has_distance = 1;
  against.result.distance_m = 9.0;
  monocle::AgentFrameReport strong = fresh_answer("strong", 0.9F, true);
  monocle::AgentFrameReport measuring = fresh_answer("measuring", 0.7F, true);
  measuring.result.has_distance = 1;
  measuring.result.distance_m = 0.8;
  measuring.result.has_ttc = 1;
  measuring.result.ttc_s = 1.2;
  monocle::FusedArbiter fused(0.0, identity_calibration({"against", "strong", "measuring"}));
  const monocle::Decision decision = fused.decide(0, {against, strong, measuring});
  ASSERT_TRUE(decision.obstacle);
  EXPECT_EQ(decision.agent.value_or(""), "strong");
  EXPECT_EQ(decision.runner_up.value_or(""), "measuring");
  EXPECT_DOUBLE_EQ(decision.distance_m.value_or(-1.0), 0.8);
  EXPECT_DOUBLE_EQ(decision.ttc_s.value_or(-1.0), 1.2);
}

}  // namespace
