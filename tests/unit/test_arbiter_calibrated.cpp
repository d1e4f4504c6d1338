// The calibrated arbiter: the answer most likely right wins, not the one
// stated most confidently.
#include <monocle/decide/arbiter.hpp>
#include <monocle/decide/ranking_arbiter.hpp>

#include <gtest/gtest.h>

#include "agent_reports.hpp"

#include <string>

namespace {

using monocle::test::fresh_answer;

monocle::AgentCalibration flat(const std::string& id, double right) {
  monocle::AgentCalibration agent;
  agent.agent_id = id;
  agent.version = "1.0.0";
  agent.any_answer = monocle::ConfidenceMap{
      monocle::CalibrationMethod::isotonic, {0.0, 1.0}, {right, right}, 1.0, 0.0, 100};
  return agent;
}

TEST(CalibratedArbiter, TheAnswerMostLikelyRightWinsOverTheMostConfidentOne) {
  monocle::ConfidenceCalibration calibration;
  calibration.agents = {flat("boastful", 0.55), flat("modest", 0.85)};
  const std::vector<monocle::AgentFrameReport> reports{fresh_answer("boastful", 0.95F, true),
                                                       fresh_answer("modest", 0.6F, false)};
  monocle::CalibratedArbiter calibrated(0.0, calibration);
  const monocle::Decision decision = calibrated.decide(0, reports);
  EXPECT_EQ(decision.agent.value_or(""), "modest");
  EXPECT_FALSE(decision.obstacle);
  EXPECT_NEAR(decision.confidence, 0.85, 1e-6);  // the calibrated probability, not 0.6
  EXPECT_EQ(decision.arbiter, std::string("calibrated"));
  ASSERT_EQ(decision.probability_right.size(), 2U);
  EXPECT_NEAR(decision.probability_right[0].value_or(-1), 0.55, 1e-9);

  monocle::MostConfidentArbiter most_confident(0.0);
  EXPECT_EQ(most_confident.decide(0, reports).agent.value_or(""), "boastful");
}

TEST(CalibratedArbiter, AnAgentWithoutAnEntryKeepsItsStatedConfidence) {
  monocle::ConfidenceCalibration calibration;
  calibration.agents = {flat("known", 0.7)};
  monocle::CalibratedArbiter calibrated(0.0, calibration);
  const monocle::Decision decision = calibrated.decide(
      0, {fresh_answer("known", 0.99F, true), fresh_answer("third_party", 0.8F, false)});
  EXPECT_EQ(decision.agent.value_or(""), "third_party");
  EXPECT_FALSE(decision.probability_right[1].has_value());
}

TEST(CalibratedArbiter, HysteresisKeepsTheLeaderOnCalibratedScores) {
  monocle::ConfidenceCalibration calibration;
  calibration.agents = {flat("a", 0.80), flat("b", 0.84)};
  monocle::CalibratedArbiter calibrated(0.1, calibration);
  EXPECT_EQ(calibrated.decide(0, {fresh_answer("a", 0.9F, true)}).agent.value_or(""), "a");
  const monocle::Decision held =
      calibrated.decide(1, {fresh_answer("a", 0.9F, true), fresh_answer("b", 0.9F, false)});
  EXPECT_EQ(held.agent.value_or(""), "a");
  EXPECT_TRUE(held.held_by_hysteresis);
}

TEST(MakeArbiter, BuildsThePolicyTheOntologyNames) {
  monocle::HostSettings host;
  EXPECT_EQ(monocle::make_arbiter(host, std::nullopt)->kind(),
            monocle::ArbiterKind::most_confident);
  host.arbiter = monocle::ArbiterKind::calibrated;
  EXPECT_EQ(monocle::make_arbiter(host, monocle::ConfidenceCalibration{})->kind(),
            monocle::ArbiterKind::calibrated);
  host.arbiter = monocle::ArbiterKind::fused;
  EXPECT_EQ(monocle::make_arbiter(host, monocle::ConfidenceCalibration{})->kind(),
            monocle::ArbiterKind::fused);
}

}  // namespace
