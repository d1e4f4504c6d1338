// The decision must not rest on a stale answer: the agent the host chose last
// frame, and any agent whose scene judgement could now beat that choice, run
// their full estimation this frame whatever their execution rate says,
// unless the urgency rule lets their answer stand (clear, far from danger).
#include <monocle/agent/agent_instance.hpp>
#include <monocle/plugin/plugin_library.hpp>
#include <monocle/schedule/scheduler_factory.hpp>

#include "agent_settings.hpp"
#include "test_frame.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

namespace {

std::unique_ptr<monocle::AgentInstance> make_agent(monocle::MessageSpace& space,
                                                   const std::string& id, double confidence) {
  return monocle::test::make_test_agent(
      monocle::test::load_test_plugin("good", "monocle_agent_test_good.so"), space, id,
      {{"confidence", std::to_string(confidence)}, {"post_messages", "0"}});
}

monocle::Message from_host(const std::string& receiver, const char* concept_name, double value) {
  return monocle::Message{"host", receiver, MONOCLE_INFORM, concept_name, "", value, 0};
}

// Counts the low-confidence agent's estimations over 30 frames with `inbox`
// delivered on every frame.
int unsure_agent_runs(const std::vector<monocle::Message>& inbox) {
  monocle::MessageSpace space;
  std::vector<std::unique_ptr<monocle::AgentInstance>> agents;
  agents.push_back(make_agent(space, "sure", 0.9));
  agents.push_back(make_agent(space, "unsure", 0.2));
  const auto scheduler = monocle::make_scheduler(monocle::ScheduleKind::adaptive, agents, {});
  const cv::Mat image(48, 64, CV_8UC1, cv::Scalar(90));
  std::vector<monocle::AgentFrameReport> reports;
  int runs = 0;
  for (int i = 0; i < 30; ++i) {
    const monocle::test::TestFrame frame(image, static_cast<uint64_t>(i), i / 30.0);
    scheduler->run_frame(frame.frame(), inbox, reports);
    runs += reports[1].ran ? 1 : 0;
  }
  return runs;
}

TEST(SchedulerFreshness, AnUnsuitedAgentRunsRarelyWhenNobodyListensToIt) {
  // The decision's score (0.9) is beyond what the unsure agent (0.2) can reach.
  const int runs = unsure_agent_runs({from_host("", monocle::kDecisionConcept, 0.9),
                                      from_host("sure", monocle::kLeaderConcept, 0.9)});
  EXPECT_LE(runs, 5);
}

TEST(SchedulerFreshness, TheLeaderRunsEveryFrame) {
  const int runs = unsure_agent_runs({from_host("", monocle::kDecisionConcept, 0.2),
                                      from_host("unsure", monocle::kLeaderConcept, 0.2)});
  EXPECT_EQ(runs, 30);
}

TEST(SchedulerFreshness, AChallengerThatCouldWinRunsEveryFrame) {
  // The last decision scored 0.15: the unsure agent's 0.2 would beat it.
  const int runs = unsure_agent_runs({from_host("", monocle::kDecisionConcept, 0.15),
                                      from_host("sure", monocle::kLeaderConcept, 0.15)});
  EXPECT_EQ(runs, 30);
}

// Counts the leader's estimations over 30 frames of `gray_level` (the good
// agent answers TTC 1.5 s on a dark frame, an infinite TTC on a bright one)
// under the danger rule of 1 m and 2 s, with the leader message on every frame.
int leader_runs(int gray_level) {
  monocle::MessageSpace space;
  std::vector<std::unique_ptr<monocle::AgentInstance>> agents;
  agents.push_back(make_agent(space, "sure", 0.9));
  const auto scheduler = monocle::make_scheduler(monocle::ScheduleKind::adaptive, agents, {});
  const cv::Mat image(48, 64, CV_8UC1, cv::Scalar(gray_level));
  const monocle_danger danger{sizeof(monocle_danger), 1.0, 2.0};
  const std::vector<monocle::Message> inbox{from_host("", monocle::kDecisionConcept, 0.9),
                                            from_host("sure", monocle::kLeaderConcept, 0.9)};
  std::vector<monocle::AgentFrameReport> reports;
  int runs = 0;
  for (int i = 0; i < 30; ++i) {
    const monocle::test::TestFrame frame(image, static_cast<uint64_t>(i), i / 15.0);
    monocle_frame with_danger = frame.frame();
    with_danger.danger = &danger;
    scheduler->run_frame(with_danger, inbox, reports);
    runs += reports[0].ran ? 1 : 0;
  }
  return runs;
}

TEST(SchedulerFreshness, ACalmLeaderLetsItsAnswerStandForAFewFrames) {
  // Clear, never reached: every fifth frame (an answer stands 0.3 s, 4 frames at 15 fps).
  EXPECT_EQ(leader_runs(200), 6);
}

TEST(SchedulerFreshness, ALeaderNearDangerRunsEveryFrame) {
  EXPECT_EQ(leader_runs(40), 30);  // TTC 1.5 s: an obstacle by the 2 s rule
}

}  // namespace
