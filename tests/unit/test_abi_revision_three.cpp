// ABI revision 3 through the real binary: with --learned-state DIR the host
// creates DIR/<agent id>/ for each agent of revision 3 or later and offers
// it as host->state_dir, so what an agent leaves there is there on the next
// run; without the option it offers NULL. Revision-2 and frozen revision-1
// plugins load and run beside it and get no folder.
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using monocle::test::TempDir;
using nlohmann::json;

// The plugins folder of the run: both state probes and the frozen v1 agent.
fs::path plugin_folder(const TempDir& dir) {
  return monocle::test::plugin_folder_of(
      dir.path(), {"state/monocle_agent_state_probe.so", "state/monocle_agent_state_probe_v2.so",
                   "frozen_v1/monocle_agent_frozen_v1.so"});
}

std::vector<json> run_probes(const TempDir& dir, const std::vector<std::string>& extra) {
  std::vector<json> lines = monocle::test::run_sample(
      dir.path(), "version: 1\nagents:\n  state_probe: {}\n  state_probe_v2: {}\n  frozen_v1: {}\n",
      plugin_folder(dir), 3, extra);
  EXPECT_EQ(lines.size(), 3U);
  for (const json& line : lines) {
    for (const char* agent : {"state_probe", "state_probe_v2", "frozen_v1"}) {
      EXPECT_TRUE(line["agents"].contains(agent)) << agent << " did not run: " << line.dump();
    }
  }
  return lines;
}

TEST(AbiRevisionThree, LearnedStateFolderReachesTheAgentAndOutlivesTheRun) {
  const TempDir dir;
  const fs::path state = dir / "state";
  const std::vector<json> first = run_probes(dir, {"--learned-state", state.string()});
  ASSERT_FALSE(first.empty());
  const json& values = first.front()["agents"]["state_probe"]["values"];
  EXPECT_EQ(values["has_state_dir"], 1.0);
  EXPECT_EQ(values["state_dir_is_folder"], 1.0) << "the host creates the folder";
  EXPECT_EQ(values["previous_runs"], 0.0);
  EXPECT_TRUE(fs::exists(state / "state_probe" / "runs.txt")) << "written at destroy";

  const std::vector<json> second = run_probes(dir, {"--learned-state", state.string()});
  ASSERT_FALSE(second.empty());
  EXPECT_EQ(second.front()["agents"]["state_probe"]["values"]["previous_runs"], 1.0);
}

TEST(AbiRevisionThree, WithoutTheOptionTheFolderIsNull) {
  const TempDir dir;
  const std::vector<json> lines = run_probes(dir, {});
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front()["agents"]["state_probe"]["values"]["has_state_dir"], 0.0);
}

TEST(AbiRevisionThree, OlderPluginsRunBesideItAndGetNoFolder) {
  const TempDir dir;
  const fs::path state = dir / "state";
  const std::vector<json> lines = run_probes(dir, {"--learned-state", state.string()});
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front()["agents"]["state_probe_v2"]["values"]["has_state_dir"], 0.0);
  EXPECT_TRUE(fs::is_directory(state / "state_probe"));
  EXPECT_FALSE(fs::exists(state / "state_probe_v2"));
  EXPECT_FALSE(fs::exists(state / "frozen_v1"));
}

}  // namespace
