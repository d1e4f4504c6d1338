// What `monocle run` says on the terminal and how it ends, with the real
// binary and the real agents on the bundled sample: warnings only by
// default, a warning when floor_detection cannot work, and after Ctrl-C or
// SIGTERM the shell's exit code with every decision and the summary written.
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using monocle::test::HostChild;
using monocle::test::HostRun;
using monocle::test::read_json_lines;
using monocle::test::run_host;
using monocle::test::TempDir;

const fs::path kSource = MONOCLE_SOURCE_DIR;

std::vector<std::string> sample_run(const TempDir& dir, std::vector<std::string> extra) {
  std::vector<std::string> args{"run",
                                "--config",
                                (kSource / "config/ontology.yaml").string(),
                                "--source",
                                (kSource / "tests/data/sample/video.avi").string(),
                                "--plugin-path",
                                MONOCLE_PLUGIN_DIR,
                                "--out",
                                (dir / "out.jsonl").string(),
                                "--summary",
                                (dir / "summary.json").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

size_t lines_in(const fs::path& file) {
  std::ifstream in(file);
  size_t count = 0;
  for (std::string line; std::getline(in, line);) ++count;
  return count;
}

TEST(RunTerminal, DefaultLevelShowsWarningsOnly) {
  const TempDir dir;
  const HostRun run = run_host(sample_run(
      dir, {"--imu", (kSource / "tests/data/sample/imu.csv").string(), "--max-frames", "5"}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // config/ontology.yaml says warn: no plugin folder, no applied defaults.
  EXPECT_EQ(run.err.find("[info]"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("orientation"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("5 frames from"), std::string::npos) << run.err;  // the summary
}

TEST(RunTerminal, LogLevelInfoStillShowsTheSetUp) {
  const TempDir dir;
  const HostRun run =
      run_host(sample_run(dir, {"--imu", (kSource / "tests/data/sample/imu.csv").string(),
                                "--max-frames", "2", "--log-level", "info"}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("plugins: searched"), std::string::npos) << run.err;
}

TEST(RunTerminal, WarnsWhenFloorDetectionHasNoOrientation) {
  const TempDir dir;
  const HostRun run = run_host(sample_run(dir, {"--max-frames", "2"}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("[warning] floor_detection is enabled but the camera orientation is "
                         "unknown (no --imu, no --pitch)"),
            std::string::npos)
      << run.err;
  const HostRun pitched = run_host(sample_run(dir, {"--max-frames", "2", "--pitch", "-30"}));
  ASSERT_EQ(pitched.exit_code, 0) << pitched.err;
  EXPECT_EQ(pitched.err.find("orientation is unknown"), std::string::npos) << pitched.err;
  const HostRun alone = run_host(sample_run(dir, {"--max-frames", "2", "--only", "optical_flow"}));
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  EXPECT_EQ(alone.err.find("orientation is unknown"), std::string::npos) << alone.err;
  // A camera section's mounting pitch gives the orientation too.
  monocle::test::write_text(dir / "mounted.yaml",
                            "version: 1\ncamera: {height_m: 0.8, hfov_deg: 60, pitch_deg: -30}\n"
                            "agents:\n  floor_detection: {}\n");
  std::vector<std::string> args = sample_run(dir, {"--max-frames", "2"});
  args[2] = (dir / "mounted.yaml").string();  // after "run", "--config"
  const HostRun mounted = run_host(args);
  ASSERT_EQ(mounted.exit_code, 0) << mounted.err;
  EXPECT_EQ(mounted.err.find("orientation is unknown"), std::string::npos) << mounted.err;
}

// Starts the sample paced like a camera (150 frames at 15 fps: 10 s), waits
// for the first decisions, then sends `signal_number`.
HostRun interrupted_run(const TempDir& dir, int signal_number) {
  HostChild child(
      sample_run(dir, {"--imu", (kSource / "tests/data/sample/imu.csv").string(), "--realtime"}));
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (lines_in(dir / "out.jsonl") < 5 && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  child.signal(signal_number);
  return child.wait();
}

void expect_everything_written(const TempDir& dir) {
  const auto lines = read_json_lines(dir / "out.jsonl");
  ASSERT_GE(lines.size(), 5U);
  EXPECT_LT(lines.size(), 150U) << "the run was not interrupted";
  for (size_t i = 0; i < lines.size(); ++i) EXPECT_EQ(lines[i].at("frame"), i);
  const auto summary = nlohmann::json::parse(monocle::test::read_text(dir / "summary.json"));
  EXPECT_EQ(summary.at("end_reason"), "interrupted");
  EXPECT_EQ(summary.at("frames"), lines.size());
  EXPECT_FALSE(summary.at("input_failed").get<bool>());
}

TEST(RunTerminal, CtrlCExitsWith130AfterWritingEverything) {
  const TempDir dir;
  const HostRun run = interrupted_run(dir, SIGINT);
  EXPECT_EQ(run.exit_code, 130) << run.err;
  expect_everything_written(dir);
  EXPECT_NE(run.err.find("(interrupted)"), std::string::npos) << run.err;  // the summary text
}

TEST(RunTerminal, SigtermExitsWith143AfterWritingEverything) {
  const TempDir dir;
  const HostRun run = interrupted_run(dir, SIGTERM);
  EXPECT_EQ(run.exit_code, 143) << run.err;
  expect_everything_written(dir);
}

}  // namespace
