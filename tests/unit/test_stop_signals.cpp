// Stopping a run (issue 11: "SIGINT/SIGTERM always honoured within a
// second"): the first SIGINT, SIGTERM or SIGHUP ends the run after the
// current frame with every line and the summary written, even while an
// agent in this process is stuck in a call that never returns (its work is
// abandoned, not waited for); a second signal ends the process at once,
// keeping every line written so far. The real binary, the faulty agent
// hanging in process on frame 10 of the bundled sample.
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

namespace {

using monocle::test::eventually;
using monocle::test::HostChild;
using monocle::test::lines_in;
using monocle::test::read_json_lines;
using monocle::test::read_text;
using monocle::test::TempDir;
using monocle::test::write_text;

const std::filesystem::path kSample =
    std::filesystem::path(MONOCLE_SOURCE_DIR) / "tests" / "data" / "sample";
constexpr size_t kHangFrame = 10;

std::vector<std::string> hanging_run(const TempDir& dir, const std::string& schedule) {
  write_text(dir / "ontology.yaml", "version: 1\nhost:\n  schedule: " + schedule +
                                        "\nagents:\n  test_good: {}\n  test_faulty:\n"
                                        "    period: {min: 1, max: 1}\n"
                                        "    params: {how: hang, on_frame: 10}\n");
  return {"run",
          "--config",
          (dir / "ontology.yaml").string(),
          "--source",
          (kSample / "video.avi").string(),
          "--plugin-path",
          std::string(MONOCLE_TEST_PLUGIN_DIR) + "/faulty",
          "--plugin-path",
          std::string(MONOCLE_TEST_PLUGIN_DIR) + "/good",
          "--out",
          (dir / "out.jsonl").string(),
          "--summary",
          (dir / "summary.json").string()};
}

// Started, and held by the hang: the frames before it are written, and no
// more for a while (the in-process deadline is seconds away).
void wait_for_the_hang(const TempDir& dir) {
  ASSERT_TRUE(eventually([&] { return lines_in(dir / "out.jsonl") >= kHangFrame; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_EQ(lines_in(dir / "out.jsonl"), kHangFrame) << "the hang did not hold the run";
}

class StopSignals : public ::testing::TestWithParam<std::string> {};

TEST_P(StopSignals, SigintDuringAnInProcessHangEndsTheRunWithTheSummary) {
  const TempDir dir;
  HostChild host(hanging_run(dir, GetParam()));
  wait_for_the_hang(dir);
  host.signal(SIGINT);
  const auto run = host.wait();
  EXPECT_EQ(run.exit_code, 130) << run.err;
  EXPECT_EQ(read_json_lines(dir / "out.jsonl").size(), kHangFrame);  // each line parses
  const auto summary = nlohmann::json::parse(read_text(dir / "summary.json"));
  EXPECT_EQ(summary.at("end_reason"), "interrupted");
  EXPECT_EQ(summary.at("frames").get<size_t>(), kHangFrame);
  // Ended by the stop, not by the call's deadline: the stuck call was
  // abandoned because the run was stopped.
  const auto& faulty = summary.at("agents").at(1);
  ASSERT_EQ(faulty.at("id"), "test_faulty");
  EXPECT_NE(faulty.at("quarantine_reason")
                .get<std::string>()
                .find("interrupted: the run was "
                      "stopped"),
            std::string::npos)
      << faulty.dump();
}

TEST_P(StopSignals, SigtermAndSighupEndTheRunAsSigintDoes) {
  for (const int signal_number : {SIGTERM, SIGHUP}) {
    const TempDir dir;
    HostChild host(hanging_run(dir, GetParam()));
    wait_for_the_hang(dir);
    host.signal(signal_number);
    const auto run = host.wait();
    EXPECT_EQ(run.exit_code, 128 + signal_number) << run.err;
    const auto summary = nlohmann::json::parse(read_text(dir / "summary.json"));
    EXPECT_EQ(summary.at("end_reason"), "interrupted") << "signal " << signal_number;
  }
}

// The first signal gives the stuck call half a second before abandoning
// it; a second signal in that time ends the process at once: the lines
// written so far are kept, the summary is not written (its file, opened
// before the run to check it can be, stays empty).
TEST_P(StopSignals, ASecondSignalEndsTheProcessAtOnceKeepingTheLines) {
  const TempDir dir;
  HostChild host(hanging_run(dir, GetParam()));
  wait_for_the_hang(dir);
  host.signal(SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  host.signal(SIGINT);
  const auto run = host.wait();
  EXPECT_EQ(run.exit_code, 130) << run.err;
  EXPECT_EQ(read_json_lines(dir / "out.jsonl").size(), kHangFrame);
  EXPECT_TRUE(!std::filesystem::exists(dir / "summary.json") ||
              read_text(dir / "summary.json").empty());
}

// A live source with nothing to give (every buffer dropped before the
// appsink): the wait for its next frame ends on the signal too.
TEST(StopSignalsLive, SigintWhileAPipelineDeliversNothingEndsTheRun) {
  const TempDir dir;
  write_text(dir / "ontology.yaml", "version: 1\nagents:\n  test_good: {}\n");
  HostChild host({"run", "--config", (dir / "ontology.yaml").string(), "--source",
                  "videotestsrc is-live=true ! identity drop-probability=1.0 ! appsink",
                  "--plugin-path", std::string(MONOCLE_TEST_PLUGIN_DIR) + "/good", "--out",
                  (dir / "out.jsonl").string(), "--summary", (dir / "summary.json").string(),
                  "--log-level", "info"});
  // Started: the source is open and the run waits for its first frame.
  ASSERT_TRUE(eventually([&] { return std::filesystem::exists(dir / "out.jsonl"); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  host.signal(SIGINT);
  const auto run = host.wait();
  EXPECT_EQ(run.exit_code, 130) << run.err;
  const auto summary = nlohmann::json::parse(read_text(dir / "summary.json"));
  EXPECT_EQ(summary.at("end_reason"), "interrupted");
  EXPECT_EQ(summary.at("frames"), 0);
}

INSTANTIATE_TEST_SUITE_P(BothSchedules, StopSignals, ::testing::Values("adaptive", "all-threads"),
                         [](const auto& test_param) {
                           return test_param.param == "adaptive" ? std::string("adaptive")
                                                                 : std::string("all_threads");
                         });

}  // namespace
