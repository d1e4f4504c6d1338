// `monocle eval` stopped by Ctrl-C through the real binary: it ends after the
// clip it is on, the report it leaves is valid JSON holding the clips
// finished so far, and the exit code says it was interrupted (130), as
// `monocle run` does.
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>

namespace {

using monocle::test::HostChild;
using monocle::test::TempDir;

TEST(EvalInterrupted, CtrlCExitsWith130AndKeepsAValidReport) {
  const TempDir dir;
  // The bundled sample forty times over: long enough to interrupt in the
  // middle, each clip a full adaptive run.
  std::string manifest = "clips:\n";
  const std::string sample = std::string(MONOCLE_SOURCE_DIR) + "/tests/data/sample/video.avi";
  for (int i = 0; i < 40; ++i) {
    manifest += "  - name: sample" + std::to_string(i) + "\n    source: " + sample + "\n";
  }
  monocle::test::write_text(dir / "manifest.yaml", manifest);
  HostChild child({"eval", "--manifest", (dir / "manifest.yaml").string(), "--out",
                   (dir / "out").string(), "--config",
                   std::string(MONOCLE_SOURCE_DIR) + "/config/ontology.yaml", "--plugin-path",
                   MONOCLE_PLUGIN_DIR, "--modes", "adaptive", "--no-pictures"});
  // The report is rewritten after every clip: its first appearance means the
  // evaluation is under way.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!std::filesystem::exists(dir / "out" / "report.json") &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  child.signal(SIGINT);
  const monocle::test::HostRun run = child.wait();
  EXPECT_EQ(run.exit_code, 130) << run.err;
  const auto report = nlohmann::json::parse(monocle::test::read_text(dir / "out" / "report.json"));
  EXPECT_GE(report.at("clips").size(), 1U);
  EXPECT_LT(report.at("clips").size(), 40U) << "the evaluation was not interrupted";
}

}  // namespace
