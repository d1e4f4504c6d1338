// `monocle eval --learned-state DIR` through the real binary: every session
// (clip after clip, in manifest order) is offered DIR/<agent id>/ like
// `monocle run --learned-state`, so what an agent learns on one clip is there
// on the next. The revision-3 test plugin state_probe leaves a line per
// session and reports how many it found.
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;
using monocle::test::TempDir;

TEST(EvalLearnedState, EverySessionFindsWhatTheOnesBeforeItLeft) {
  const TempDir dir;
  const fs::path plugins = dir / "plugins";
  fs::create_directories(plugins);
  fs::copy_file(fs::path(MONOCLE_TEST_PLUGIN_DIR) / "state/monocle_agent_state_probe.so",
                plugins / "monocle_agent_state_probe.so");
  monocle::test::write_text(dir / "ontology.yaml", "version: 1\nagents:\n  state_probe: {}\n");
  const std::string sample = std::string(MONOCLE_SOURCE_DIR) + "/tests/data/sample/";
  std::string manifest = "clips:\n";
  for (const char* name : {"first", "second", "third"}) {
    manifest.append("  - name: ")
        .append(name)
        .append("\n    source: ")
        .append(sample)
        .append("video.avi\n    labels: ")
        .append(sample)
        .append("labels.csv\n");
  }
  monocle::test::write_text(dir / "manifest.yaml", manifest);
  const fs::path state = dir / "state";
  const monocle::test::HostRun run = monocle::test::run_host(
      {"eval", "--manifest", (dir / "manifest.yaml").string(), "--out", (dir / "out").string(),
       "--config", (dir / "ontology.yaml").string(), "--plugin-path", plugins.string(), "--modes",
       "adaptive", "--no-pictures", "--learned-state", state.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(monocle::test::read_text(state / "state_probe" / "runs.txt"), "run\nrun\nrun\n");
  const auto third = monocle::test::read_json_lines(dir / "out" / "third.adaptive.jsonl");
  ASSERT_FALSE(third.empty());
  EXPECT_EQ(third.front()["agents"]["state_probe"]["values"]["previous_runs"], 2.0);
}

}  // namespace
