// The sequential schedule (host.schedule: sequential): every agent, full
// estimation, every frame, one after another on the thread that calls it.
#include <monocle/agent/agent_instance.hpp>
#include <monocle/ontology/ontology_parse.hpp>
#include <monocle/plugin/plugin_library.hpp>
#include <monocle/schedule/scheduler_factory.hpp>

#include "agent_settings.hpp"
#include "test_frame.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <thread>

namespace {

using monocle::AgentFrameReport;
using monocle::AgentInstance;
using monocle::ScheduleKind;
using monocle::test::make_test_agent;

// What the scheduling probe reports as its "thread" value, for this thread.
double this_thread_tag() {
  return static_cast<double>(std::hash<std::thread::id>{}(std::this_thread::get_id()) %
                             (uint64_t{1} << 52U));
}

double value_of(const AgentFrameReport& report, const std::string& name) {
  for (uint32_t i = 0; i < report.result.value_count; ++i) {
    if (name == report.result.values[i].name) return report.result.values[i].value;
  }
  ADD_FAILURE() << report.agent_id << " reported no value '" << name << "'";
  return -1.0;
}

struct Probes {
  monocle::MessageSpace space;
  std::vector<std::unique_ptr<AgentInstance>> agents;
  Probes() {
    const auto probe =
        monocle::test::load_test_plugin("scheduling", "monocle_agent_scheduling_probe.so");
    // Unsuited (confidence 0.05, period up to 10) and suited: the adaptive
    // schedule would throttle the first; the sequential one must not.
    agents.push_back(make_test_agent(probe, space, "unsuited",
                                     {{"confidence", "0.05"}, {"confidence_after", "0.05"}}));
    agents.push_back(make_test_agent(probe, space, "suited"));
  }
};

std::vector<std::vector<AgentFrameReport>> run_frames(ScheduleKind kind, Probes& probes,
                                                      int frames) {
  const monocle::HostSettings settings;
  const auto scheduler = monocle::make_scheduler(kind, probes.agents, settings);
  std::vector<std::vector<AgentFrameReport>> all;
  std::vector<AgentFrameReport> reports;
  const cv::Mat image(48, 64, CV_8UC1, cv::Scalar(90));
  for (int i = 0; i < frames; ++i) {
    const monocle::test::TestFrame frame(image, static_cast<uint64_t>(i), i / 30.0);
    scheduler->run_frame(frame.frame(), {}, reports);
    all.push_back(reports);
  }
  return all;
}

TEST(SequentialScheduler, RunsEveryAgentEveryFrameOnTheCallingThread) {
  Probes probes;
  const auto frames = run_frames(ScheduleKind::sequential, probes, 20);
  ASSERT_EQ(frames.size(), 20U);
  for (size_t f = 0; f < frames.size(); ++f) {
    ASSERT_EQ(frames[f].size(), probes.agents.size());
    for (const AgentFrameReport& report : frames[f]) {
      EXPECT_TRUE(report.ran) << "frame " << f << " " << report.agent_id;
      EXPECT_EQ(report.period, 1);
      EXPECT_EQ(report.result_frame, f);
      EXPECT_EQ(value_of(report, "process_calls"), static_cast<double>(f + 1));
      EXPECT_EQ(value_of(report, "thread"), this_thread_tag())
          << "frame " << f << " " << report.agent_id << " ran on another thread";
    }
  }
  for (const auto& agent : probes.agents) EXPECT_FALSE(agent->quarantined());
}

// The check above can fail: all-threads runs the same agents on threads of
// their own, and the adaptive schedule throttles the unsuited one.
TEST(SequentialScheduler, DiffersFromTheThreadedAndAdaptiveSchedules) {
  {
    Probes probes;
    const auto frames = run_frames(ScheduleKind::all_threads, probes, 3);
    EXPECT_NE(value_of(frames.back()[0], "thread"), this_thread_tag());
  }
  Probes probes;
  const auto frames = run_frames(ScheduleKind::adaptive, probes, 20);
  int unsuited_runs = 0;
  for (const auto& reports : frames) unsuited_runs += reports[0].ran ? 1 : 0;
  EXPECT_LT(unsuited_runs, 20);
}

TEST(SequentialScheduler, IsNamedInTheOntologyAndByTheFactory) {
  const monocle::Ontology ontology = monocle::parse_ontology(
      "version: 1\nhost:\n  schedule: sequential\nagents: {a: {}}\n", "inline.yaml");
  EXPECT_EQ(ontology.host.schedule, ScheduleKind::sequential);
  EXPECT_STREQ(monocle::to_string(ScheduleKind::sequential), "sequential");
  Probes probes;
  const monocle::HostSettings settings;
  EXPECT_STREQ(monocle::make_scheduler(ScheduleKind::sequential, probes.agents, settings)->name(),
               "sequential");
}

}  // namespace
