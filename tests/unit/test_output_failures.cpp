// Outputs that fail loudly: a decisions, messages or summary file that
// cannot be written stops the run with the file named and a non-zero exit,
// keeping what was written; options that would wrap or read NaN are refused.
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using monocle::test::HostRun;
using monocle::test::run_host;
using monocle::test::TempDir;

std::vector<std::string> sample_run(std::vector<std::string> extra) {
  std::vector<std::string> args{"run",
                                "--config",
                                std::string(MONOCLE_SOURCE_DIR) + "/config/ontology.yaml",
                                "--plugin-path",
                                MONOCLE_PLUGIN_DIR,
                                "--source",
                                std::string(MONOCLE_SOURCE_DIR) + "/tests/data/sample/video.avi",
                                "--imu",
                                std::string(MONOCLE_SOURCE_DIR) + "/tests/data/sample/imu.csv",
                                "--log-level",
                                "warn"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

TEST(OutputFailures, FullDiskForDecisionsExitsOneNamingTheFileWithASummary) {
  const TempDir dir;
  const HostRun run =
      run_host(sample_run({"--out", "/dev/full", "--summary", (dir / "summary.json").string()}));
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("cannot write /dev/full: No space left on device"), std::string::npos)
      << run.err;
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  EXPECT_TRUE(summary["output_failed"].get<bool>());
  EXPECT_LT(summary["frames"].get<int>(), 150) << "the run stopped at the failure";
}

TEST(OutputFailures, FullDiskForMessagesStopsTheRunKeepingTheDecisions) {
  const TempDir dir;
  const HostRun run = run_host(
      sample_run({"--out", (dir / "decisions.jsonl").string(), "--messages", "/dev/full"}));
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("cannot write /dev/full"), std::string::npos) << run.err;
  const std::vector<nlohmann::json> lines = monocle::test::read_json_lines(dir / "decisions.jsonl");
  EXPECT_GE(lines.size(), 1U);
  EXPECT_LT(lines.size(), 150U);
}

TEST(OutputFailures, AReaderThatGoesAwayIsAFailedWriteNotASilentDeath) {
  const TempDir dir;
  std::string command = "set -o pipefail; '" + std::string(MONOCLE_HOST_BINARY) + "'";
  for (const std::string& arg : sample_run({"--out", "-"})) command += " '" + arg + "'";
  command += " 2>'" + (dir / "err.txt").string() + "' | head -c 100 >/dev/null";
  const int status = std::system(("bash -c \"" + command + "\"").c_str());
  ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal (SIGPIPE?)";
  EXPECT_EQ(WEXITSTATUS(status), 1);
  std::ifstream err(dir / "err.txt");
  const std::string text((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("cannot write standard output: Broken pipe"), std::string::npos) << text;
  EXPECT_NE(text.find("frames"), std::string::npos) << "the summary is still printed: " << text;
}

TEST(OutputFailures, SummaryIntoAMissingFolderIsRefusedBeforeTheRun) {
  const TempDir dir;
  const HostRun run = run_host(sample_run({"--out", (dir / "decisions.jsonl").string(), "--summary",
                                           (dir / "no/such/summary.json").string()}));
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("cannot write the summary file"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "decisions.jsonl") &&
               std::filesystem::file_size(dir / "decisions.jsonl") > 0)
      << "no frame was run";
}

TEST(OutputFailures, OptionsThatWouldWrapOrReadNanAreRefused) {
  for (const auto& [option, value, message] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"--max-frames", "-1", "--max-frames must be 1 or more"},
           {"--max-frames", "0", "--max-frames must be 1 or more"},
           {"--pitch", "nan", "--pitch must be within -90..90 degrees"},
           {"--speed", "nan", "--speed must be within -100..100 m/s"},
           {"--fps", "nan", "--fps must be within (0, 1000]"}}) {
    const HostRun run = run_host(sample_run({option, value}));
    EXPECT_EQ(run.exit_code, 2) << option << " " << value << ": " << run.err;
    EXPECT_NE(run.err.find(message), std::string::npos)
        << option << " " << value << ": " << run.err;
  }
}

}  // namespace

namespace {

// OpenCV's VideoWriter::write() reports no error, so the overlay is read
// back when the run ends: a file removed (or cut short by a full disk)
// under the run is a failed output, exit 1, naming the file.
TEST(OutputFailures, AnOverlayThatIsNotWrittenWhole) {
  const TempDir dir;
  const std::filesystem::path overlay = dir / "overlay.avi";
  monocle::test::HostChild host(
      sample_run({"--out", (dir / "decisions.jsonl").string(), "--overlay", overlay.string(),
                  "--realtime", "--summary", (dir / "summary.json").string()}));
  // The overlay's trial open at start-up creates and removes the file too:
  // only once a decision is written (the first frame reached the outputs)
  // is the file there the run's own video.
  const std::filesystem::path decisions = dir / "decisions.jsonl";
  const auto first_decision_written = [&] {
    std::error_code error;
    const auto size = std::filesystem::file_size(decisions, error);  // -1 on error
    return !error && size > 0 && std::filesystem::exists(overlay, error);
  };
  for (int i = 0; i < 500 && !first_decision_written(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(first_decision_written());
  std::filesystem::remove(overlay);
  const HostRun run = host.wait();
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find(overlay.string() + ": the overlay video holds 0 of the"),
            std::string::npos)
      << run.err;
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  EXPECT_TRUE(summary["output_failed"].get<bool>());
  EXPECT_EQ(summary["frames"].get<int>(), 150) << "the decisions were all made and written";
}

}  // namespace
