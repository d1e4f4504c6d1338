// A live agent through the real ABI: calls, results, and containment of an
// agent that fails, throws or gives up.
#include <monocle/agent/agent_instance.hpp>
#include <monocle/plugin/plugin_library.hpp>

#include "agent_settings.hpp"
#include "test_frame.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

namespace {

std::shared_ptr<const monocle::PluginLibrary> load(const std::string& file) {
  return monocle::PluginLibrary::load(std::filesystem::path(MONOCLE_TEST_PLUGIN_DIR) / "good" /
                                      file);
}

monocle::test::TestFrame gray_frame(uint8_t level, uint64_t sequence) {
  return {cv::Mat(48, 64, CV_8UC1, cv::Scalar(level)), sequence,
          static_cast<double>(sequence) / 10.0};
}

TEST(AgentInstance, GoodAgentEvaluatesAndProcesses) {
  const auto plugin = load("monocle_agent_test_good.so");
  monocle::MessageSpace space;
  monocle::AgentInstance agent(plugin,
                               monocle::test::settings_with_defaults(
                                   plugin->schema(), plugin->schema().id, {{"confidence", "0.7"}}),
                               space, 3);
  const auto frame = gray_frame(40, 0);
  float confidence = 0.0F;
  EXPECT_TRUE(agent.evaluate_confidence(frame.frame(), confidence).ok);
  EXPECT_FLOAT_EQ(confidence, 0.7F);
  monocle_result result{};
  const monocle::CallOutcome outcome = agent.process(frame.frame(), result);
  ASSERT_TRUE(outcome.ok) << outcome.error;
  EXPECT_EQ(result.obstacle, 1);  // mean 40 < dark_below 100
  EXPECT_EQ(result.has_ttc, 1);
  EXPECT_DOUBLE_EQ(result.ttc_s, 1.5);
  ASSERT_EQ(result.value_count, 1U);
  EXPECT_STREQ(result.values[0].name, "mean_gray");
  EXPECT_DOUBLE_EQ(result.values[0].value, 40.0);
  // The agent posted its reading; the host set the sender.
  const auto messages = space.drain();
  ASSERT_EQ(messages.size(), 1U);
  EXPECT_EQ(messages[0].sender, "test_good");
  EXPECT_EQ(messages[0].concept_name, "mean_gray");
  EXPECT_TRUE(messages[0].is_broadcast());
}

TEST(AgentInstance, ParametersReachTheAgent) {
  const auto plugin = load("monocle_agent_test_good.so");
  monocle::MessageSpace space;
  monocle::AgentInstance agent(plugin,
                               monocle::test::settings_with_defaults(
                                   plugin->schema(), plugin->schema().id, {{"dark_below", "20"}}),
                               space, 3);
  monocle_result result{};
  ASSERT_TRUE(agent.process(gray_frame(40, 0).frame(), result).ok);
  EXPECT_EQ(result.obstacle, 0);  // 40 is not below 20
}

TEST(AgentInstance, ThrowingAgentIsContainedThenQuarantined) {
  const auto plugin = load("monocle_agent_test_failing.so");
  monocle::MessageSpace space;
  monocle::AgentInstance agent(plugin,
                               monocle::test::settings_with_defaults(
                                   plugin->schema(), plugin->schema().id, {{"how", "throw"}}),
                               space, 3);
  for (uint64_t i = 0; i < 3; ++i) {
    EXPECT_FALSE(agent.quarantined());
    monocle_result result{};
    const monocle::CallOutcome outcome = agent.process(gray_frame(10, i).frame(), result);
    EXPECT_FALSE(outcome.ok);
    EXPECT_NE(outcome.error.find("deliberate failure in frame " + std::to_string(i)),
              std::string::npos)
        << outcome.error;
  }
  EXPECT_TRUE(agent.quarantined());
  EXPECT_EQ(agent.failures(), 3U);
  EXPECT_NE(agent.quarantine_reason().find("3 consecutive failures"), std::string::npos);
  const auto messages = space.drain();
  ASSERT_EQ(messages.size(), 1U);
  EXPECT_EQ(messages[0].performative, MONOCLE_FAILURE);
  EXPECT_EQ(messages[0].concept_name, "quarantine");
}

TEST(AgentInstance, IntermittentFailuresDoNotQuarantine) {
  const auto plugin = load("monocle_agent_test_failing.so");
  monocle::MessageSpace space;
  monocle::AgentInstance agent(plugin,
                               monocle::test::settings_with_defaults(
                                   plugin->schema(), plugin->schema().id, {{"how", "every_third"}}),
                               space, 2);
  int failures = 0;
  for (uint64_t i = 0; i < 12; ++i) {
    monocle_result result{};
    if (!agent.process(gray_frame(10, i).frame(), result).ok) ++failures;
  }
  EXPECT_EQ(failures, 4);
  EXPECT_FALSE(agent.quarantined());
}

TEST(AgentInstance, FatalErrorQuarantinesAtOnce) {
  const auto plugin = load("monocle_agent_test_failing.so");
  monocle::MessageSpace space;
  monocle::AgentInstance agent(plugin,
                               monocle::test::settings_with_defaults(
                                   plugin->schema(), plugin->schema().id, {{"how", "fatal"}}),
                               space, 100);
  for (uint64_t i = 0; i < 3; ++i) {
    monocle_result result{};
    (void)agent.process(gray_frame(10, i).frame(), result);
  }
  EXPECT_TRUE(agent.quarantined());
  EXPECT_EQ(agent.failures(), 1U);
  EXPECT_NE(agent.quarantine_reason().find("fatal"), std::string::npos);
}

}  // namespace
