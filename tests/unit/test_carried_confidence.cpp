// What a carried result counts for in the decision (issue 14, agreement with
// all-threads): the lower of its estimate's confidence and the agent's cheap
// check on this frame. Counted at the cheap check alone, a carried
// optical-flow answer weighed almost twice what the same answer weighs when
// fresh (0.95 against about 0.5), and adaptive decided otherwise than
// all-threads on frames where nothing but that had changed.
#include <monocle/decide/fused_arbiter.hpp>
#include <monocle/decide/ranking_arbiter.hpp>

#include <gtest/gtest.h>

#include "agent_reports.hpp"

#include <cmath>

namespace {

using monocle::test::fresh_answer;
using monocle::test::identity_calibration;

// `id`'s answer computed `age` frames before frame 10, its cheap check now `gate`.
monocle::AgentFrameReport carried_answer(const char* id, float confidence, bool obstacle,
                                         float gate, uint64_t age) {
  monocle::AgentFrameReport report = fresh_answer(id, confidence, obstacle);
  report.ran = false;
  report.result_frame = 10 - age;
  report.gate_confidence = gate;
  return report;
}

TEST(CarriedConfidence, IsTheLowerOfTheEstimatesAndTheCheapChecks) {
  // The estimate said 0.55; the cheap check now says 0.95: it counts 0.55.
  EXPECT_FLOAT_EQ(carried_answer("flow", 0.55F, false, 0.95F, 3).confidence(), 0.55F);
  // The agent now judges the scene poorly: its old answer counts that little.
  EXPECT_FLOAT_EQ(carried_answer("flow", 0.80F, false, 0.30F, 3).confidence(), 0.30F);
  // Fresh, the estimate's own, whatever the cheap check said.
  monocle::AgentFrameReport fresh = carried_answer("flow", 0.55F, false, 0.95F, 0);
  fresh.ran = true;
  EXPECT_FLOAT_EQ(fresh.confidence(), 0.55F);
}

TEST(CarriedConfidence, ACarriedAnswerPullsTheFusedDecisionAsItsEstimateDid) {
  monocle::FusedArbiter fused(0.0, identity_calibration({"flow", "texture"}));
  const monocle::Decision decision = fused.decide(
      10, {carried_answer("flow", 0.55F, false, 0.95F, 3), fresh_answer("texture", 0.60F, true)});
  ASSERT_TRUE(decision.known);
  ASSERT_EQ(decision.contributions.size(), 2U);
  EXPECT_NEAR(decision.contributions[0].log_odds, std::log(0.45 / 0.55), 1e-4);
  // 0.60 for an obstacle against 0.55 for clear: an obstacle, as all-threads
  // decides with both fresh. At 0.95 the old "clear" won.
  EXPECT_TRUE(decision.obstacle);
}

TEST(CarriedConfidence, ACarriedAnswerDoesNotOutrankAFreshOneItWasLessSureThan) {
  monocle::MostConfidentArbiter most_confident(0.0);
  const monocle::Decision decision = most_confident.decide(
      10, {carried_answer("flow", 0.40F, false, 0.95F, 2), fresh_answer("texture", 0.60F, true)});
  ASSERT_TRUE(decision.agent.has_value());
  EXPECT_EQ(*decision.agent, "texture");
  EXPECT_TRUE(decision.obstacle);
}

}  // namespace
