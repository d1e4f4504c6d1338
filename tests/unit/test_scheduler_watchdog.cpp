// The watchdog: under a live source, an agent stuck inside one call is
// quarantined and never handed another frame, while the others carry on.
#include <monocle/schedule/adaptive_scheduler.hpp>
#include <monocle/schedule/scheduler_factory.hpp>

#include "agent_settings.hpp"
#include "host_process.hpp"
#include "test_frame.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <thread>

namespace {

using monocle::test::load_test_plugin;
using monocle::test::make_test_agent;

monocle::SchedulerOptions live(std::chrono::milliseconds watchdog) {
  monocle::SchedulerOptions options;
  options.realtime = true;
  options.frame_budget = std::chrono::milliseconds(5);
  options.watchdog = watchdog;
  return options;
}

// Frames every ~5 ms for `frames` frames; returns how often each agent ran.
std::vector<int> run_live(monocle::Scheduler& scheduler, int frames, size_t agents) {
  const cv::Mat image(48, 64, CV_8UC1, cv::Scalar(90));
  std::vector<monocle::AgentFrameReport> reports;
  std::vector<int> runs(agents, 0);
  for (int i = 0; i < frames; ++i) {
    const monocle::test::TestFrame frame(image, static_cast<uint64_t>(i), i / 200.0);
    scheduler.run_frame(frame.frame(), {}, reports);
    for (size_t a = 0; a < agents; ++a) runs[a] += reports[a].ran ? 1 : 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return runs;
}

TEST(SchedulerWatchdog, AgentStuckInACallIsQuarantinedAndTheOthersGoOn) {
  monocle::MessageSpace space;
  const auto probe = load_test_plugin("scheduling", "monocle_agent_scheduling_probe.so");
  std::vector<std::unique_ptr<monocle::AgentInstance>> agents;
  agents.push_back(make_test_agent(probe, space, "healthy", {{"confidence", "1"}}));
  agents.push_back(
      make_test_agent(probe, space, "stuck", {{"confidence", "1"}, {"process_sleep_ms", "600"}}));
  {
    monocle::AdaptiveScheduler scheduler(agents, 2, live(std::chrono::milliseconds(100)));
    const std::vector<int> runs = run_live(scheduler, 60, agents.size());
    EXPECT_GE(runs[0], 30);  // the healthy agent kept running
    EXPECT_LE(runs[1], 1);   // the stuck one finished its one call at most
    EXPECT_EQ(scheduler.abandoned_calls(), 1U);
    // The abandoned call must not outlive its agent (hang_guard.hpp): this
    // one is slow, not hung, so wait for it to come back before the agents
    // go; then the scheduler joins its pool as usual.
    EXPECT_TRUE(monocle::test::eventually([&] { return scheduler.abandoned_calls() == 0; }));
  }
  EXPECT_FALSE(agents[0]->quarantined());
  ASSERT_TRUE(agents[1]->quarantined());
  EXPECT_NE(agents[1]->quarantine_reason().find("watchdog"), std::string::npos)
      << agents[1]->quarantine_reason();
  bool told = false;
  for (const monocle::Message& message : space.drain()) {
    told |= message.concept_name == "quarantine" &&
            message.content.find("watchdog") != std::string::npos;
  }
  EXPECT_TRUE(told);
}

TEST(SchedulerWatchdog, SlowButFinishingAgentIsLeftAlone) {
  monocle::MessageSpace space;
  const auto probe = load_test_plugin("scheduling", "monocle_agent_scheduling_probe.so");
  std::vector<std::unique_ptr<monocle::AgentInstance>> agents;
  agents.push_back(
      make_test_agent(probe, space, "slow", {{"confidence", "1"}, {"process_sleep_ms", "20"}}));
  {
    monocle::AdaptiveScheduler scheduler(agents, 1, live(std::chrono::milliseconds(200)));
    const std::vector<int> runs = run_live(scheduler, 40, agents.size());
    EXPECT_GE(runs[0], 3);
  }
  EXPECT_FALSE(agents[0]->quarantined()) << agents[0]->quarantine_reason();
}

TEST(SchedulerWatchdog, LimitIsThirtyFramesAndAtLeastOneSecond) {
  EXPECT_EQ(monocle::watchdog_for(std::chrono::milliseconds(33)), std::chrono::milliseconds(1000));
  EXPECT_EQ(monocle::watchdog_for(std::chrono::milliseconds(100)), std::chrono::milliseconds(3000));
}

}  // namespace
