// A plugin thread that calls the host's services after destroy() (issue 11:
// a heap use-after-free in the host's log service, then a crash at exit):
// the host table the plugin holds stays valid and every service refuses the
// call; the plugin's code stays loaded. The faulty agent's after_destroy
// mode leaves such a thread and writes down what the host answered.
#include <monocle/agent/agent_instance.hpp>
#include <monocle/messages/message_space.hpp>

#include "agent_settings.hpp"
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

namespace {

using monocle::test::load_test_plugin;
using monocle::test::make_test_agent;

TEST(HostAfterDestroy, ServicesCalledByAPluginThreadAreRefusedSafely) {
  const monocle::test::TempDir dir;
  const std::filesystem::path report = dir / "report.txt";
  ASSERT_EQ(setenv("MONOCLE_TEST_FAULTY_REPORT", report.c_str(), 1), 0);
  monocle::MessageSpace space;
  const auto plugin = load_test_plugin("faulty", "monocle_agent_test_faulty.so");
  auto agent = make_test_agent(plugin, space, "late", {{"how", "after_destroy"}});
  agent.reset();  // destroy(): the plugin's thread starts calling the host
  // Bounded wait for the thread to say it is done (200 rounds of calls).
  for (int i = 0; i < 500 && !std::filesystem::exists(report); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  unsetenv("MONOCLE_TEST_FAULTY_REPORT");
  ASSERT_TRUE(std::filesystem::exists(report)) << "the plugin's thread did not finish";
  const std::string answers = monocle::test::read_text(report);
  EXPECT_NE(answers.find("refused_posts 200"), std::string::npos) << answers;
  EXPECT_NE(answers.find("now_ns 0"), std::string::npos) << answers;
  EXPECT_NE(answers.find("state_dir_null 1"), std::string::npos) << answers;
  // Nothing it posted reached the message space.
  for (const monocle::Message& message : space.drain()) {
    EXPECT_NE(message.concept_name, "after_destroy");
  }
}

}  // namespace
