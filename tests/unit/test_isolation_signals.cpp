// Agents in child processes and the end of the host: SIGINT mid-run ends the
// run as in process (exit 130, every line valid JSON, the summary written)
// and leaves no runner behind; a host killed outright (SIGKILL, no chance to
// clean up) takes its runners with it (PR_SET_PDEATHSIG).
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <chrono>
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

constexpr const char* kOntology = R"(version: 1
host:
  isolation: process
agents:
  test_good: {}
  test_failing: {params: {how: every_third}}
)";

// Runners started by the host `pid`: they carry "--parent PID" on their
// command line (a runner outlives its parent's process entry when orphaned).
int runners_of(int pid) {
  int count = 0;
  const std::string wanted = std::string("--parent") + '\0' + std::to_string(pid) + '\0';
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    std::ifstream file(entry.path() / "cmdline", std::ios::binary);
    const std::string cmdline((std::istreambuf_iterator<char>(file)),
                              std::istreambuf_iterator<char>());
    if (cmdline.find("monocle-agent-runner") != std::string::npos &&
        cmdline.find(wanted) != std::string::npos) {
      ++count;
    }
  }
  return count;
}

std::vector<std::string> paced_run(const TempDir& dir) {
  write_text(dir / "ontology.yaml", kOntology);
  return {"run",
          "--config",
          (dir / "ontology.yaml").string(),
          "--source",
          (kSample / "video.avi").string(),
          "--plugin-path",
          std::string(MONOCLE_TEST_PLUGIN_DIR) + "/good",
          "--realtime",
          "--out",
          (dir / "out.jsonl").string(),
          "--summary",
          (dir / "summary.json").string()};
}

TEST(IsolationSignals, SigintEndsTheRunCleanlyAndLeavesNoRunner) {
  const TempDir dir;
  HostChild host(paced_run(dir));
  const int pid = host.pid();
  ASSERT_TRUE(eventually([&] { return lines_in(dir / "out.jsonl") >= 5; }));
  EXPECT_EQ(runners_of(pid), 2);
  host.signal(SIGINT);
  const auto run = host.wait();
  EXPECT_EQ(run.exit_code, 130) << run.err;
  const auto lines = read_json_lines(dir / "out.jsonl");  // each line parses
  EXPECT_GE(lines.size(), 5U);
  const auto summary = nlohmann::json::parse(read_text(dir / "summary.json"));
  EXPECT_EQ(summary.at("end_reason"), "interrupted");
  EXPECT_EQ(summary.at("frames").get<size_t>(), lines.size());
  EXPECT_EQ(runners_of(pid), 0);
}

// The runner is inside a call that never returns when its host is killed:
// only PR_SET_PDEATHSIG can end it then (an idle runner would also leave on
// its socket's end of input).
TEST(IsolationSignals, AHostKilledOutrightTakesItsHungRunnerWithIt) {
  const TempDir dir;
  write_text(dir / "ontology.yaml", R"(version: 1
host:
  isolation: process
agents:
  test_faulty:
    period: {min: 1, max: 1}
    params: {how: hang, on_frame: 2}
)");
  HostChild host({"run", "--config", (dir / "ontology.yaml").string(), "--source",
                  (kSample / "video.avi").string(), "--plugin-path",
                  std::string(MONOCLE_TEST_PLUGIN_DIR) + "/faulty", "--out",
                  (dir / "out.jsonl").string()});
  const int pid = host.pid();
  // Frames 0 and 1 are written; frame 2's process() has been sent and hangs
  // (its deadline is over a second away).
  ASSERT_TRUE(eventually([&] { return lines_in(dir / "out.jsonl") >= 2; }));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_EQ(lines_in(dir / "out.jsonl"), 2U) << "the hang did not hold the run";
  ASSERT_EQ(runners_of(pid), 1);
  host.signal(SIGKILL);
  const auto run = host.wait();
  EXPECT_EQ(run.exit_code, 128 + SIGKILL);
  EXPECT_TRUE(eventually([&] { return runners_of(pid) == 0; }))
      << runners_of(pid) << " runner(s) outlived the host";
}

}  // namespace
