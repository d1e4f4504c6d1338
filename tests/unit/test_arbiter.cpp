// The paper's policy (confidence x weight wins), with hysteresis.
#include <monocle/decide/ranking_arbiter.hpp>

#include <gtest/gtest.h>

#include "agent_reports.hpp"

#include <string>

namespace {

// The arbiter is a pure policy over reports: no plugin, no agent instance.
struct Agent {
  std::string id;
  double weight = 1.0;
};

class ArbiterTest : public ::testing::Test {
 protected:
  static monocle::AgentFrameReport report(const Agent& agent, float confidence, bool obstacle) {
    return monocle::test::fresh_answer(agent.id, confidence, obstacle, agent.weight);
  }

  const Agent a_{"a", 1.0};
  const Agent b_{"b", 1.0};
  const Agent heavy_{"heavy", 2.0};
};

TEST_F(ArbiterTest, MostConfidentWinsAndRunnerUpIsRecorded) {
  monocle::MostConfidentArbiter arbiter(0.0);
  const auto decision = arbiter.decide(0, {report(a_, 0.4F, false), report(b_, 0.9F, true)});
  ASSERT_TRUE(decision.agent.has_value());
  EXPECT_EQ(*decision.agent, "b");
  EXPECT_TRUE(decision.obstacle);
  EXPECT_FLOAT_EQ(decision.confidence, 0.9F);
  EXPECT_EQ(decision.runner_up.value_or(""), "a");
  EXPECT_NEAR(decision.runner_up_score, 0.4, 1e-6);
}

// An agent that cannot tell yet (optical flow on its first frame) never wins
// by default: until some agent has an estimate the decision is unknown.
TEST_F(ArbiterTest, UnknownUntilSomeAgentHasAnEstimate) {
  monocle::MostConfidentArbiter arbiter(0.0);
  const auto start = arbiter.decide(0, {report(a_, 0.02F, true), report(b_, 0.0F, false)});
  EXPECT_FALSE(start.known);
  EXPECT_FALSE(start.obstacle);
  EXPECT_FALSE(start.agent.has_value());
  const auto later = arbiter.decide(1, {report(a_, 0.02F, true), report(b_, 0.3F, false)});
  EXPECT_TRUE(later.known);
  EXPECT_EQ(later.agent.value_or(""), "b");
  EXPECT_FALSE(later.runner_up.has_value());  // the unsure one takes no part at all
}

TEST_F(ArbiterTest, WeightMultipliesConfidence) {
  monocle::MostConfidentArbiter arbiter(0.0);
  const auto decision = arbiter.decide(0, {report(b_, 0.9F, false), report(heavy_, 0.5F, true)});
  EXPECT_EQ(decision.agent.value_or(""), "heavy");
  EXPECT_NEAR(decision.score, 1.0, 1e-6);
}

TEST_F(ArbiterTest, NoResultsMeansNoAgentAndNoObstacle) {
  monocle::MostConfidentArbiter arbiter(0.0);
  monocle::AgentFrameReport pending;
  pending.agent_id = a_.id;
  const auto decision = arbiter.decide(0, {pending});
  EXPECT_FALSE(decision.agent.has_value());
  EXPECT_FALSE(decision.obstacle);
}

TEST_F(ArbiterTest, QuarantinedAgentsDoNotTakePart) {
  monocle::MostConfidentArbiter arbiter(0.0);
  auto sick = report(b_, 0.99F, true);
  sick.quarantined = true;
  const auto decision = arbiter.decide(0, {report(a_, 0.3F, false), sick});
  EXPECT_EQ(decision.agent.value_or(""), "a");
}

TEST_F(ArbiterTest, HysteresisHoldsUnderAlternatingCloseConfidences) {
  monocle::MostConfidentArbiter arbiter(0.1);
  std::vector<std::string> chosen;
  for (uint64_t frame = 0; frame < 20; ++frame) {
    const bool even = frame % 2 == 0;
    const auto decision = arbiter.decide(
        frame, {report(a_, even ? 0.60F : 0.55F, false), report(b_, even ? 0.55F : 0.62F, true)});
    chosen.push_back(decision.agent.value_or(""));
  }
  // "a" leads on frame 0 and is never beaten by the 0.1 margin.
  for (const std::string& id : chosen) EXPECT_EQ(id, "a");
}

TEST_F(ArbiterTest, WithoutHysteresisTheSameInputFlickers) {
  monocle::MostConfidentArbiter arbiter(0.0);
  int switches = 0;
  std::string last;
  for (uint64_t frame = 0; frame < 20; ++frame) {
    const bool even = frame % 2 == 0;
    const auto decision = arbiter.decide(
        frame, {report(a_, even ? 0.60F : 0.55F, false), report(b_, even ? 0.55F : 0.62F, true)});
    if (!last.empty() && decision.agent.value_or("") != last) ++switches;
    last = decision.agent.value_or("");
  }
  EXPECT_EQ(switches, 19);
}

TEST_F(ArbiterTest, ClearChallengerTakesOverDespiteHysteresis) {
  monocle::MostConfidentArbiter arbiter(0.1);
  (void)arbiter.decide(0, {report(a_, 0.6F, false), report(b_, 0.3F, true)});
  const auto decision = arbiter.decide(1, {report(a_, 0.6F, false), report(b_, 0.75F, true)});
  EXPECT_EQ(decision.agent.value_or(""), "b");
  EXPECT_FALSE(decision.held_by_hysteresis);
}

}  // namespace
