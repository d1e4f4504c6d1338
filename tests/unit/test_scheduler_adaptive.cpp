// The adaptive scheduler with real plugins: execution rates that follow the
// agents' confidence, strands that never let two threads into one agent,
// latest-frame-wins under --realtime, and faulty agents contained.
#include <monocle/agent/agent_instance.hpp>
#include <monocle/plugin/plugin_library.hpp>
#include <monocle/schedule/adaptive_scheduler.hpp>
#include <monocle/schedule/scheduler_factory.hpp>

#include "agent_settings.hpp"
#include "test_frame.hpp"

#include <gtest/gtest.h>

#include "result_values.hpp"

#include <opencv2/core.hpp>

#include <chrono>
#include <map>
#include <thread>

namespace {

using monocle::AgentFrameReport;
using monocle::AgentInstance;
using monocle::test::make_test_agent;

std::shared_ptr<const monocle::PluginLibrary> load(const std::string& folder,
                                                   const std::string& file) {
  return monocle::test::load_test_plugin(folder, file);
}

std::shared_ptr<const monocle::PluginLibrary> probe() {
  return load("scheduling", "monocle_agent_scheduling_probe.so");
}

// Runs `frames` frames through `scheduler`; returns every frame's reports.
std::vector<std::vector<AgentFrameReport>> run_frames(monocle::Scheduler& scheduler, int frames,
                                                      std::chrono::milliseconds pause = {}) {
  const cv::Mat image(48, 64, CV_8UC1, cv::Scalar(90));
  std::vector<std::vector<AgentFrameReport>> all;
  std::vector<AgentFrameReport> reports;
  for (int i = 0; i < frames; ++i) {
    const monocle::test::TestFrame frame(image, static_cast<uint64_t>(i), i / 30.0);
    scheduler.run_frame(frame.frame(), {}, reports);
    all.push_back(reports);
    if (pause.count() > 0) std::this_thread::sleep_for(pause);
  }
  return all;
}

// Full estimations by agent `agent` in frames [from, to).
int runs_of(const std::vector<std::vector<AgentFrameReport>>& frames, size_t agent, size_t from,
            size_t to) {
  int runs = 0;
  for (size_t f = from; f < to && f < frames.size(); ++f) runs += frames[f][agent].ran ? 1 : 0;
  return runs;
}

int runs_of(const std::vector<std::vector<AgentFrameReport>>& frames, size_t agent) {
  return runs_of(frames, agent, 0, frames.size());
}

double value_of(const AgentFrameReport& report, const std::string& name) {
  const std::optional<double> value = monocle::test::find_value(report.result, name);
  if (!value.has_value()) ADD_FAILURE() << "no value " << name;
  return value.value_or(-1.0);
}

monocle::SchedulerOptions replay() {
  return {};
}
monocle::SchedulerOptions realtime(std::chrono::microseconds budget) {
  return {true, budget};
}

TEST(AdaptiveScheduler, LowConfidenceAgentEstimatesLessOftenThanConfidentOne) {
  monocle::MessageSpace space;
  std::vector<std::unique_ptr<AgentInstance>> agents;
  agents.push_back(make_test_agent(probe(), space, "confident", {{"confidence", "0.95"}}));
  agents.push_back(make_test_agent(probe(), space, "unsuited", {{"confidence", "0.05"}}));
  monocle::AdaptiveScheduler scheduler(agents, 2, replay());
  const auto frames = run_frames(scheduler, 60);

  EXPECT_EQ(runs_of(frames, 0), 60);  // period round(10 - 0.95 * 9) = 1
  EXPECT_EQ(runs_of(frames, 1), 6);   // period 10: frames 0, 10, ..., 50
  EXPECT_EQ(frames.back()[0].period, 1);
  EXPECT_EQ(frames.back()[1].period, 10);
  // Every frame judges the scene, whether or not it estimates.
  for (const auto& reports : frames) {
    EXPECT_TRUE(reports[1].evaluated);
    EXPECT_FLOAT_EQ(reports[1].gate_confidence, 0.05F);
  }
}

TEST(AdaptiveScheduler, CarriedResultKeepsItsFrameAndAge) {
  monocle::MessageSpace space;
  std::vector<std::unique_ptr<AgentInstance>> agents;
  agents.push_back(make_test_agent(probe(), space, "unsuited", {{"confidence", "0.0"}}, 1, 4));
  monocle::AdaptiveScheduler scheduler(agents, 1, replay());
  const auto frames = run_frames(scheduler, 8);
  for (uint64_t f = 0; f < frames.size(); ++f) {
    const AgentFrameReport& report = frames[f][0];
    EXPECT_EQ(report.ran, f % 4 == 0) << "frame " << f;
    ASSERT_TRUE(report.has_result);
    EXPECT_EQ(report.result_frame, f - f % 4);
    EXPECT_EQ(report.age(f), f % 4);
    EXPECT_DOUBLE_EQ(value_of(report, "frame"), static_cast<double>(f - f % 4));
  }
}

TEST(AdaptiveScheduler, RatesFollowConfidenceChangesWithinAFewFrames) {
  constexpr size_t kSwitch = 25;
  monocle::MessageSpace space;
  std::vector<std::unique_ptr<AgentInstance>> agents;
  agents.push_back(
      make_test_agent(probe(), space, "losing",
                      {{"confidence", "1"}, {"confidence_after", "0"}, {"switch_frame", "25"}}));
  agents.push_back(
      make_test_agent(probe(), space, "gaining",
                      {{"confidence", "0"}, {"confidence_after", "1"}, {"switch_frame", "25"}}));
  monocle::AdaptiveScheduler scheduler(agents, 2, replay());
  const auto frames = run_frames(scheduler, 60);

  // Before the switch: one every frame, the other every 10 frames.
  EXPECT_EQ(runs_of(frames, 0, 0, kSwitch), 25);
  EXPECT_EQ(runs_of(frames, 1, 0, kSwitch), 3);  // 0, 10, 20
  // The gaining agent estimates again within two frames of its scene
  // improving (its last run was frame 20, ten frames would be frame 30),
  // and every frame once settled.
  EXPECT_GE(runs_of(frames, 1, kSwitch, kSwitch + 2), 1);
  EXPECT_EQ(runs_of(frames, 1, kSwitch + 6, 60), 60 - static_cast<int>(kSwitch) - 6);
  EXPECT_LE(frames[kSwitch + 2][1].period, 2);
  // The losing agent backs off within a few frames, then runs rarely.
  EXPECT_GE(frames[kSwitch + 2][0].period, 8);
  EXPECT_EQ(frames[kSwitch + 6][0].period, 10);
  EXPECT_LE(runs_of(frames, 0, kSwitch + 10, 60), 4);
}

TEST(AdaptiveScheduler, ACheckThatMovesSinceTheEstimationMakesItDueAtOnce) {
  // Two rarely running agents whose cheap check moves by 0.2 (more than the
  // urgency rule's scene change of 0.15) between two of their estimations,
  // one up and one down: each estimates on that very frame, not when its
  // period comes round; a check that stays put adds nothing.
  monocle::MessageSpace space;
  std::vector<std::unique_ptr<AgentInstance>> agents;
  agents.push_back(make_test_agent(
      probe(), space, "rising",
      {{"confidence", "0.2"}, {"confidence_after", "0.4"}, {"switch_frame", "19"}}));
  agents.push_back(make_test_agent(
      probe(), space, "falling",
      {{"confidence", "0.4"}, {"confidence_after", "0.2"}, {"switch_frame", "21"}}));
  monocle::AdaptiveScheduler scheduler(agents, 2, replay());
  const auto frames = run_frames(scheduler, 40);

  // Before the switch only the period: every 8 frames at 0.2, 6 at 0.4.
  EXPECT_EQ(runs_of(frames, 0, 0, 19), 3);  // 0, 8, 16
  EXPECT_EQ(runs_of(frames, 1, 0, 21), 4);  // 0, 6, 12, 18
  EXPECT_TRUE(frames[19][0].ran) << "period 8 from frame 16 would wait until 24";
  EXPECT_TRUE(frames[21][1].ran) << "a falling check would lengthen the period";
  // The estimation on the moved check is the new baseline: no second one at once.
  EXPECT_FALSE(frames[20][0].ran);
  EXPECT_FALSE(frames[22][1].ran);
}

TEST(AdaptiveScheduler, ReplayGivesTheSameRunsEveryTime) {
  const auto record = [] {
    monocle::MessageSpace space;
    std::vector<std::unique_ptr<AgentInstance>> agents;
    agents.push_back(
        make_test_agent(probe(), space, "a", {{"confidence", "0.3"}, {"check_sleep_ms", "1"}}));
    agents.push_back(make_test_agent(
        probe(), space, "b",
        {{"confidence", "0.9"}, {"confidence_after", "0.2"}, {"switch_frame", "12"}}));
    agents.push_back(make_test_agent(probe(), space, "c", {{"confidence", "0.6"}}));
    monocle::AdaptiveScheduler scheduler(agents, 3, replay());
    std::vector<std::tuple<bool, int, uint64_t>> trace;
    for (const auto& reports : run_frames(scheduler, 40)) {
      for (const AgentFrameReport& report : reports)
        trace.emplace_back(report.ran, report.period, report.result_frame);
    }
    return trace;
  };
  EXPECT_EQ(record(), record());
}

// Several probes that sleep inside their calls, on more threads than
// agents, fed frames faster than they finish: any two calls into one agent
// at once make that agent fail fatally and be quarantined.
void expect_no_reentry(const monocle::SchedulerOptions& options, int frames,
                       std::chrono::milliseconds pause = {}) {
  monocle::MessageSpace space;
  std::vector<std::unique_ptr<AgentInstance>> agents;
  for (const char* id : {"p1", "p2", "p3"}) {
    agents.push_back(
        make_test_agent(probe(), space, id,
                        {{"confidence", "1"}, {"check_sleep_ms", "2"}, {"process_sleep_ms", "3"}}));
  }
  std::vector<std::vector<AgentFrameReport>> all;
  {
    monocle::AdaptiveScheduler scheduler(agents, 4, options);
    all = run_frames(scheduler, frames, pause);
  }
  for (size_t a = 0; a < agents.size(); ++a) {
    EXPECT_FALSE(agents[a]->quarantined())
        << agents[a]->id() << ": " << agents[a]->quarantine_reason();
    EXPECT_EQ(agents[a]->failures(), 0U);
    // Every estimation reported exactly once, none lost or doubled.
    int reported = 0;
    double last_calls = 0.0;
    for (const auto& reports : all) {
      if (!reports[a].ran) continue;
      ++reported;
      last_calls = value_of(reports[a], "process_calls");
    }
    EXPECT_GT(reported, 0);
    EXPECT_DOUBLE_EQ(last_calls, static_cast<double>(reported));
  }
}

TEST(AdaptiveScheduler, StrandsNeverEnterOneAgentFromTwoThreadsInReplay) {
  expect_no_reentry(replay(), 20);
}

TEST(AdaptiveScheduler, StrandsNeverEnterOneAgentFromTwoThreadsInRealtime) {
  // Frames come every millisecond or so, faster than the probes finish.
  expect_no_reentry(realtime(std::chrono::microseconds(500)), 60, std::chrono::milliseconds(1));
}

TEST(AdaptiveScheduler, SlowAgentNeitherHoldsBackOthersNorQueuesFramesInRealtime) {
  monocle::MessageSpace space;
  std::vector<std::unique_ptr<AgentInstance>> agents;
  agents.push_back(make_test_agent(probe(), space, "fast", {{"confidence", "1"}}));
  agents.push_back(
      make_test_agent(probe(), space, "slow", {{"confidence", "1"}, {"process_sleep_ms", "40"}}));
  constexpr int kFrames = 60;
  monocle::AdaptiveScheduler scheduler(agents, 2, realtime(std::chrono::milliseconds(20)));
  // The test paces frames like a fast camera; what it checks is counts.
  const auto frames = run_frames(scheduler, kFrames, std::chrono::milliseconds(2));
  const monocle::AdaptiveSchedulerStats stats = scheduler.stats();

  const int fast = runs_of(frames, 0);
  const int slow = runs_of(frames, 1);
  EXPECT_GE(fast, kFrames * 3 / 4) << "the fast agent waited for the slow one";
  EXPECT_GE(slow, 1);
  EXPECT_LT(slow, fast / 2);
  // Nothing queued: one frame at most in an agent's hands, the rest skipped.
  EXPECT_EQ(stats.max_pending_per_agent, 1);
  EXPECT_GE(stats.busy_skips, static_cast<uint64_t>(kFrames / 2));
  EXPECT_EQ(stats.frames, static_cast<uint64_t>(kFrames));
  // While busy the slow agent's last result is carried, and shows its age.
  bool saw_carried = false;
  for (uint64_t f = 0; f < frames.size(); ++f) {
    const AgentFrameReport& report = frames[f][1];
    if (!report.ran && report.has_result) {
      saw_carried = true;
      EXPECT_GE(report.age(f), 1U);
    }
  }
  EXPECT_TRUE(saw_carried);
}

TEST(AdaptiveScheduler, QuarantinedAgentInThePoolDoesNotStopTheOthers) {
  for (const bool live : {false, true}) {
    SCOPED_TRACE(live ? "realtime" : "replay");
    monocle::MessageSpace space;
    std::vector<std::unique_ptr<AgentInstance>> agents;
    agents.push_back(make_test_agent(load("good", "monocle_agent_test_failing.so"), space,
                                     "failing", {{"how", "fatal"}}));
    agents.push_back(make_test_agent(probe(), space, "healthy", {{"confidence", "1"}}));
    monocle::AdaptiveScheduler scheduler(agents, 2,
                                         live ? realtime(std::chrono::milliseconds(50)) : replay());
    const auto frames = run_frames(scheduler, 20);
    EXPECT_TRUE(agents[0]->quarantined());
    EXPECT_TRUE(frames.back()[0].quarantined);
    EXPECT_FALSE(frames.back()[0].ran);
    EXPECT_GE(runs_of(frames, 1), live ? 15 : 20);
    EXPECT_FALSE(agents[1]->quarantined());
  }
}

TEST(AdaptiveScheduler, MakeSchedulerPicksAdaptiveByDefault) {
  monocle::MessageSpace space;
  std::vector<std::unique_ptr<AgentInstance>> agents;
  agents.push_back(make_test_agent(probe(), space, "a", {}));
  const monocle::HostSettings settings;
  EXPECT_STREQ(monocle::make_scheduler(settings.schedule, agents, settings)->name(), "adaptive");
  EXPECT_STREQ(
      monocle::make_scheduler(monocle::ScheduleKind::all_threads, agents, settings)->name(),
      "all-threads");
}

}  // namespace
