// One AgentInstance with isolation: process, through the real runner: the
// same answers, messages and failures as in process; a crash is one failed
// call, then a restart, then (restart.max used up) a quarantine.
#include <monocle/agent/agent_instance.hpp>
#include <monocle/plugin/plugin_library.hpp>

#include "agent_settings.hpp"
#include "test_frame.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <optional>
#include <string>

namespace {

using monocle::AgentInstance;
using monocle::IsolationKind;
using monocle::MessageSpace;
using monocle::test::load_test_plugin;
using monocle::test::settings_with_defaults;

monocle::test::TestFrame gray_frame(uint8_t level, uint64_t sequence, int width = 64,
                                    int height = 48) {
  cv::Mat image(height, width, CV_8UC1, cv::Scalar(level));
  image.row(0).setTo(cv::Scalar(255));  // not uniform: the whole plane must cross
  return {image, sequence, static_cast<double>(sequence) / 10.0};
}

monocle::AgentSettings isolated(monocle::AgentSettings settings, int restart_max = 3) {
  settings.isolation = IsolationKind::process;
  settings.restart.max = restart_max;
  settings.restart.backoff_s = 0.0;
  return settings;
}

double value_of(const monocle_result& result, const std::string& name) {
  for (uint32_t i = 0; i < result.value_count; ++i) {
    if (name == result.values[i].name) return result.values[i].value;
  }
  ADD_FAILURE() << "no value " << name;
  return -1.0;
}

TEST(AgentIsolation, AnswersAndPostsTheSameInAndOutOfProcess) {
  const auto plugin = load_test_plugin("good", "monocle_agent_test_good.so");
  const auto settings = settings_with_defaults(plugin->schema(), "test_good", {{"mode", "ramp"}});
  MessageSpace near_space;
  MessageSpace far_space;
  AgentInstance near(plugin, settings, near_space, 3);
  AgentInstance far(plugin, isolated(settings), far_space, 3);
  EXPECT_EQ(far.isolation(), IsolationKind::process);
  // Sizes change on the way, so frame slots are outgrown and remapped.
  const int widths[] = {64, 320, 640, 64, 320};
  for (uint64_t i = 0; i < 5; ++i) {
    const auto frame =
        gray_frame(static_cast<uint8_t>(30 + 40 * i), i, widths[i], widths[i] * 3 / 4);
    float near_confidence = -1.0F;
    float far_confidence = -1.0F;
    ASSERT_TRUE(near.evaluate_confidence(frame.frame(), near_confidence).ok);
    const auto evaluated = far.evaluate_confidence(frame.frame(), far_confidence);
    ASSERT_TRUE(evaluated.ok) << evaluated.error;
    EXPECT_FLOAT_EQ(far_confidence, near_confidence);
    monocle_result near_result{};
    monocle_result far_result{};
    ASSERT_TRUE(near.process(frame.frame(), near_result).ok);
    const auto processed = far.process(frame.frame(), far_result);
    ASSERT_TRUE(processed.ok) << processed.error;
    EXPECT_EQ(far_result.obstacle, near_result.obstacle);
    EXPECT_FLOAT_EQ(far_result.confidence, near_result.confidence);
    EXPECT_DOUBLE_EQ(far_result.ttc_s, near_result.ttc_s);
    EXPECT_EQ(far_result.region.width, widths[i]);
    EXPECT_DOUBLE_EQ(value_of(far_result, "mean_gray"), value_of(near_result, "mean_gray"));
    // What the agent posted arrives from its process with the same sender.
    const auto near_messages = near_space.drain();
    const auto far_messages = far_space.drain();
    ASSERT_EQ(far_messages.size(), near_messages.size());
    ASSERT_EQ(far_messages.size(), 1U);
    EXPECT_EQ(far_messages[0].sender, "test_good");
    EXPECT_EQ(far_messages[0].concept_name, near_messages[0].concept_name);
    EXPECT_DOUBLE_EQ(far_messages[0].value, near_messages[0].value);
    EXPECT_EQ(far_messages[0].frame, i);
  }
  EXPECT_EQ(far.restarts(), 0U);
  EXPECT_EQ(far.failures(), 0U);
}

// OpenCV's thread count is process-wide: the host sets its own from
// host.opencv_threads (session.cpp), and the runner must set the agent's
// process the same way, or the agent's calls cost differently out of process.
TEST(AgentIsolation, TheRunnerAppliesTheHostsOpenCvThreads) {
  const auto plugin = load_test_plugin("threads", "monocle_agent_threads_probe.so");
  const auto settings = settings_with_defaults(plugin->schema(), "threads_probe", {});
  const auto frame = gray_frame(100, 0);
  // 1, the shipped value, and 3: a runner left at OpenCV's default reports
  // one figure (its pool's size) for both, so one of them fails.
  for (const int threads : {1, 3}) {
    MessageSpace space;
    AgentInstance far(plugin, isolated(settings), space, 3, std::nullopt, threads);
    monocle_result result{};
    const auto processed = far.process(frame.frame(), result);
    ASSERT_TRUE(processed.ok) << processed.error;
    EXPECT_EQ(value_of(result, "opencv_threads"), threads);
  }
}

TEST(AgentIsolation, MessagesReachTheAgentInItsProcess) {
  const auto plugin = load_test_plugin("faulty", "monocle_agent_test_faulty.so");
  MessageSpace space;
  AgentInstance agent(
      plugin, isolated(settings_with_defaults(plugin->schema(), "test_faulty", {{"how", "none"}})),
      space, 3);
  for (int i = 0; i < 3; ++i) {
    agent.deliver(monocle::Message{"host", "", MONOCLE_INFORM, "decision", "", 0.5, 0});
  }
  const auto frame = gray_frame(100, 0);
  monocle_result result{};
  ASSERT_TRUE(agent.process(frame.frame(), result).ok);
  EXPECT_DOUBLE_EQ(value_of(result, "messages"), 3.0);
}

TEST(AgentIsolation, AFailingCallCrossesAsItsStatusAndText) {
  const auto plugin = load_test_plugin("good", "monocle_agent_test_failing.so");
  MessageSpace space;
  AgentInstance agent(
      plugin,
      isolated(settings_with_defaults(plugin->schema(), "test_failing", {{"how", "throw"}})), space,
      3);
  const auto frame = gray_frame(100, 4);
  monocle_result result{};
  const auto outcome = agent.process(frame.frame(), result);
  EXPECT_FALSE(outcome.ok);
  EXPECT_NE(outcome.error.find("deliberate failure in frame 4"), std::string::npos)
      << outcome.error;
  EXPECT_EQ(agent.restarts(), 0U);  // an error status is not a lost process
  EXPECT_FALSE(agent.quarantined());
}

TEST(AgentIsolation, ACrashIsOneFailedCallThenARestartThenAQuarantine) {
  const auto plugin = load_test_plugin("faulty", "monocle_agent_test_faulty.so");
  MessageSpace space;
  AgentInstance agent(plugin,
                      isolated(settings_with_defaults(plugin->schema(), "test_faulty",
                                                      {{"how", "crash"}, {"on_frame", "1"}}),
                               1),
                      space, 100);
  monocle_result result{};
  ASSERT_TRUE(agent.process(gray_frame(100, 0).frame(), result).ok);
  const auto crashed = agent.process(gray_frame(100, 1).frame(), result);
  EXPECT_FALSE(crashed.ok);
  EXPECT_NE(crashed.error.find("crash: runner killed by signal 11 (SIGSEGV) in process()"),
            std::string::npos)
      << crashed.error;
  EXPECT_FALSE(agent.quarantined());
  // The next call runs in a new process, which has not seen frame 1.
  const auto after = agent.process(gray_frame(100, 2).frame(), result);
  ASSERT_TRUE(after.ok) << after.error;
  EXPECT_EQ(agent.restarts(), 1U);
  EXPECT_DOUBLE_EQ(value_of(result, "frame"), 2.0);
  // restart.max 1 is used up: the next loss quarantines.
  EXPECT_FALSE(agent.process(gray_frame(100, 1).frame(), result).ok);
  EXPECT_TRUE(agent.quarantined());
  EXPECT_NE(agent.quarantine_reason().find("restart.max 1 used up"), std::string::npos)
      << agent.quarantine_reason();
  int restart_messages = 0;
  int quarantine_messages = 0;
  for (const auto& message : space.drain()) {
    restart_messages += message.concept_name == "restart" ? 1 : 0;
    quarantine_messages += message.concept_name == "quarantine" ? 1 : 0;
  }
  EXPECT_EQ(restart_messages, 2);  // lost, then back
  EXPECT_EQ(quarantine_messages, 1);
}

}  // namespace
