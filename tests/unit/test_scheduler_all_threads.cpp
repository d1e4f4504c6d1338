// The all-threads baseline: every agent, full estimation, every frame, each
// on its own thread, joined per frame.
#include <monocle/agent/agent_instance.hpp>
#include <monocle/plugin/plugin_library.hpp>
#include <monocle/schedule/all_threads_scheduler.hpp>
#include <monocle/schedule/sequential_scheduler.hpp>

#include "agent_settings.hpp"
#include "test_frame.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <map>

namespace {

using monocle::AgentFrameReport;
using monocle::AgentInstance;
using monocle::test::make_test_agent;

std::shared_ptr<const monocle::PluginLibrary> load(const std::string& folder,
                                                   const std::string& file) {
  return monocle::test::load_test_plugin(folder, file);
}

std::vector<std::vector<AgentFrameReport>> run_frames(monocle::Scheduler& scheduler, int frames) {
  std::vector<std::vector<AgentFrameReport>> all;
  std::vector<AgentFrameReport> reports;
  for (int i = 0; i < frames; ++i) {
    // Alternating dark and bright frames: the good agent's verdict changes.
    const cv::Mat image(48, 64, CV_8UC1, cv::Scalar(i % 2 == 0 ? 40 : 200));
    const monocle::test::TestFrame frame(image, static_cast<uint64_t>(i), i / 30.0);
    scheduler.run_frame(frame.frame(), {}, reports);
    all.push_back(reports);
  }
  return all;
}

TEST(AllThreadsScheduler, EveryAgentEstimatesEveryFrameLikeTheSequentialSchedule) {
  monocle::MessageSpace space;
  std::vector<std::unique_ptr<AgentInstance>> agents;
  const auto good = load("good", "monocle_agent_test_good.so");
  agents.push_back(
      make_test_agent(good, space, "unsuited", {{"confidence", "0.05"}, {"post_messages", "0"}}));
  agents.push_back(make_test_agent(good, space, "alternating",
                                   {{"mode", "alternating"}, {"post_messages", "0"}}));
  const auto threaded = run_frames(*monocle::make_all_threads_scheduler(agents), 12);
  const auto sequential = run_frames(*monocle::make_sequential_scheduler(agents), 12);

  for (size_t f = 0; f < threaded.size(); ++f) {
    for (size_t a = 0; a < agents.size(); ++a) {
      const AgentFrameReport& report = threaded[f][a];
      EXPECT_TRUE(report.ran) << "frame " << f << " agent " << a;  // even at confidence 0.05
      EXPECT_EQ(report.period, 1);
      EXPECT_EQ(report.result_frame, f);
      EXPECT_EQ(report.agent_id, agents[a]->id());
      EXPECT_EQ(report.result.obstacle, sequential[f][a].result.obstacle);
      EXPECT_FLOAT_EQ(report.result.confidence, sequential[f][a].result.confidence);
      EXPECT_EQ(report.result.obstacle, f % 2 == 0 ? 1 : 0);
    }
  }
}

TEST(AllThreadsScheduler, OneThreadPerAgentNeverEntersAnAgentTwice) {
  monocle::MessageSpace space;
  std::vector<std::unique_ptr<AgentInstance>> agents;
  const auto probe = load("scheduling", "monocle_agent_scheduling_probe.so");
  for (const char* id : {"p1", "p2", "p3"}) {
    agents.push_back(
        make_test_agent(probe, space, id, {{"check_sleep_ms", "1"}, {"process_sleep_ms", "1"}}));
  }
  const auto frames = run_frames(*monocle::make_all_threads_scheduler(agents), 15);
  for (const auto& agent : agents) EXPECT_FALSE(agent->quarantined()) << agent->quarantine_reason();
  for (size_t a = 0; a < agents.size(); ++a) {
    EXPECT_EQ(frames.back()[a].result.values[0].value, 15.0);  // process_calls
  }
}

TEST(AllThreadsScheduler, QuarantinedAgentDoesNotStopTheOthers) {
  monocle::MessageSpace space;
  std::vector<std::unique_ptr<AgentInstance>> agents;
  agents.push_back(make_test_agent(load("good", "monocle_agent_test_failing.so"), space, "failing",
                                   {{"how", "fatal"}}));
  agents.push_back(make_test_agent(load("good", "monocle_agent_test_good.so"), space, "good", {}));
  const auto frames = run_frames(*monocle::make_all_threads_scheduler(agents), 10);
  EXPECT_TRUE(agents[0]->quarantined());
  EXPECT_TRUE(frames.back()[0].quarantined);
  for (const auto& reports : frames) EXPECT_TRUE(reports[1].ran);
}

}  // namespace
