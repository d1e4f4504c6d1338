// How soon an answer could change what the robot does (core/schedule/urgency.hpp):
// a clear answer far beyond the danger thresholds may stand a few frames; an
// obstacle, an answer near a threshold, one without a measure, one the scene
// moved away from, or one as old as the agent's longest period may not.
#include <monocle/schedule/urgency.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using monocle::CarryVerdict;

constexpr double kFrameS = 1.0 / 15.0;
constexpr int kMaxAge = 10;

struct Scene {
  monocle_danger danger{sizeof(monocle_danger), 1.0, 2.0};
  monocle_frame frame{};

  // The frame `age` frames after the result's (frame 100 at 15 fps).
  const monocle_frame& at_age(uint64_t age) {
    frame.struct_size = sizeof(frame);
    frame.sequence = 100 + age;
    frame.timestamp_s = static_cast<double>(100 + age) * kFrameS;
    frame.danger = &danger;
    return frame;
  }
};

// A clear result computed on frame 100 with this frame's judgement 0.8.
monocle::AgentFrameReport clear_result() {
  monocle::AgentFrameReport report;
  report.has_result = true;
  report.result_frame = 100;
  report.result_t = 100 * kFrameS;
  report.result_gate_confidence = 0.8F;
  report.evaluated = true;
  report.gate_confidence = 0.8F;
  report.result.struct_size = sizeof(report.result);
  report.result.obstacle = 0;
  return report;
}

monocle::AgentFrameReport with_ttc(double ttc_s) {
  monocle::AgentFrameReport report = clear_result();
  report.result.has_ttc = 1;
  report.result.ttc_s = ttc_s;
  return report;
}

monocle::AgentFrameReport with_distance(double distance_m) {
  monocle::AgentFrameReport report = clear_result();
  report.result.has_distance = 1;
  report.result.distance_m = distance_m;
  return report;
}

CarryVerdict judge(const monocle::AgentFrameReport& report, Scene& scene, uint64_t age,
                   int max_age = kMaxAge, const monocle::UrgencyRule& rule = {}) {
  return monocle::judge_carry(report, scene.at_age(age), max_age, rule);
}

// The rule without its time bound, to see the others at work.
monocle::UrgencyRule unbounded() {
  monocle::UrgencyRule rule;
  rule.max_age_s = 100.0;
  return rule;
}

TEST(Urgency, AResultOfThisFrameIsFreshAndNoResultIsNothingToCarry) {
  Scene scene;
  EXPECT_EQ(judge(with_ttc(10.0), scene, 0), CarryVerdict::fresh);
  monocle::AgentFrameReport none;
  EXPECT_EQ(judge(none, scene, 3), CarryVerdict::no_result);
}

TEST(Urgency, AClearTtcFarBeyondTheRuleMayStand) {
  Scene scene;
  EXPECT_EQ(judge(with_ttc(10.0), scene, 1), CarryVerdict::calm);
  EXPECT_EQ(judge(with_ttc(10.0), scene, 4), CarryVerdict::calm);
  // Moving away (negative TTC) or not approaching (infinite): danger out of reach.
  EXPECT_EQ(judge(with_ttc(-3.0), scene, 4), CarryVerdict::calm);
  EXPECT_EQ(judge(with_ttc(std::numeric_limits<double>::infinity()), scene, 4), CarryVerdict::calm);
}

TEST(Urgency, ATtcWithinTwiceTheRuleMustBeFresh) {
  Scene scene;
  EXPECT_EQ(judge(with_ttc(3.9), scene, 1), CarryVerdict::near_danger);
  EXPECT_EQ(judge(with_ttc(std::nan("")), scene, 1), CarryVerdict::no_measure);
}

TEST(Urgency, OnlyAShareOfTheTimeLeftMayPass) {
  Scene scene;
  // TTC 6 s against a 2 s rule: 4 s left, a quarter of it is 1 s = 15 frames.
  EXPECT_EQ(judge(with_ttc(6.0), scene, 14, 100, unbounded()), CarryVerdict::calm);
  EXPECT_EQ(judge(with_ttc(6.0), scene, 16, 100, unbounded()), CarryVerdict::near_danger);
}

TEST(Urgency, ADistanceIsJudgedWithTheSpeedWhenItIsKnown) {
  Scene scene;
  EXPECT_EQ(judge(with_distance(5.0), scene, 4), CarryVerdict::calm);  // speed unknown: age bound
  EXPECT_EQ(judge(with_distance(1.9), scene, 1), CarryVerdict::near_danger);
  monocle_frame frame = scene.at_age(9);  // 0.6 s later at 4 m/s: 2.6 m now, within 2 x 1 m?
  frame.speed_known = 1;
  frame.speed_mps = 4.0;
  // 4 m left at 4 m/s = 1 s, a quarter of it 0.25 s: 0.6 s is too long.
  EXPECT_EQ(monocle::judge_carry(with_distance(5.0), frame, kMaxAge, unbounded()),
            CarryVerdict::near_danger);
  frame = scene.at_age(3);  // 0.2 s at 4 m/s: 4.2 m now, within the quarter
  frame.speed_known = 1;
  frame.speed_mps = 4.0;
  EXPECT_EQ(monocle::judge_carry(with_distance(5.0), frame, kMaxAge), CarryVerdict::calm);
  EXPECT_EQ(judge(with_distance(std::numeric_limits<double>::infinity()), scene, 3),
            CarryVerdict::calm);
}

TEST(Urgency, BothMeasuresMustBeCalm) {
  Scene scene;
  monocle::AgentFrameReport report = with_ttc(10.0);
  report.result.has_distance = 1;
  report.result.distance_m = 1.5;
  EXPECT_EQ(judge(report, scene, 1), CarryVerdict::near_danger);
}

TEST(Urgency, AnObstacleAnswerIsNeverCarriedForTheDecision) {
  Scene scene;
  monocle::AgentFrameReport report = with_ttc(10.0);
  report.result.obstacle = 1;  // an agent without a measure that says obstacle, say
  EXPECT_EQ(judge(report, scene, 1), CarryVerdict::obstacle);
}

TEST(Urgency, AnAnswerWithoutAMeasureTheRuleJudgesMustBeFresh) {
  Scene scene;
  EXPECT_EQ(judge(clear_result(), scene, 1), CarryVerdict::no_measure);
  scene.danger.ttc_s = 0.0;  // the ontology has no TTC rule: a TTC alone says nothing
  EXPECT_EQ(judge(with_ttc(10.0), scene, 1), CarryVerdict::no_measure);
}

TEST(Urgency, ASceneChangeSeenByTheCheapCheckEndsTheCarry) {
  Scene scene;
  monocle::AgentFrameReport report = with_ttc(10.0);
  report.gate_confidence = 0.6F;  // was 0.8 on the result's frame
  EXPECT_EQ(judge(report, scene, 1), CarryVerdict::scene_changed);
  report.gate_confidence = 0.7F;
  EXPECT_EQ(judge(report, scene, 1), CarryVerdict::calm);
}

TEST(Urgency, TheOntologysLongestPeriodStillBoundsTheAge) {
  Scene scene;
  EXPECT_EQ(judge(with_ttc(100.0), scene, 2, 3), CarryVerdict::calm);
  EXPECT_EQ(judge(with_ttc(100.0), scene, 3, 3), CarryVerdict::too_old);
}

TEST(Urgency, HoweverCalmAnAnswerStandsAtMostATimeBound) {
  Scene scene;  // 0.3 s: 4 frames at 15 fps
  EXPECT_EQ(judge(with_ttc(100.0), scene, 4), CarryVerdict::calm);
  EXPECT_EQ(judge(with_ttc(100.0), scene, 5), CarryVerdict::too_old);
}

TEST(Urgency, EveryVerdictHasItsText) {
  EXPECT_STREQ(monocle::carry_verdict_text(CarryVerdict::calm), "calm");
  EXPECT_STREQ(monocle::carry_verdict_text(CarryVerdict::near_danger), "near danger");
}

}  // namespace
