// Agents in child processes (isolation: process) against faults no
// in-process containment survives: a null dereference, a call that never
// returns, memory without end. The real binary, the three real agents from
// the shipped plugin folder beside tests/plugins/faulty_agent.cpp, the
// bundled sample, under both schedules: the run completes, every decision
// line is valid JSON, the others' decisions go on after the fault, and the
// summary and the message space name the fault, the restarts and the
// quarantine. In process, the same crash takes the host down (what
// docs/reliability.md says is kept).
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace {

using monocle::test::read_json_lines;
using monocle::test::run_host;
using monocle::test::TempDir;
using monocle::test::write_text;

const std::filesystem::path kSample =
    std::filesystem::path(MONOCLE_SOURCE_DIR) / "tests" / "data" / "sample";
constexpr int kFrames = 40;
constexpr int kFaultFrame = 10;
const char* const kRealAgents[] = {"optical_flow", "appearance_variation", "floor_detection"};

// The faulty agent's folder; the real agents come from the shipped folder,
// which the host searches after every --plugin-path.
std::string faulty_folder() {
  return std::string(MONOCLE_TEST_PLUGIN_DIR) + "/faulty";
}

struct Fault {
  std::string how;      // the faulty agent's 'how'
  bool repeat = false;  // strikes again on every frame after the first
  int restart_max = 0;
  std::string isolation = "process";
  std::string extra;  // more keys of the faulty agent's entry
};

std::string ontology_for(const Fault& fault, const std::string& schedule) {
  return "version: 1\nhost:\n  schedule: " + schedule + "\n  isolation: " + fault.isolation +
         "\n  quarantine_after: 5\nagents:\n  optical_flow: {}\n  appearance_variation: {}\n"
         "  floor_detection: {}\n  test_faulty:\n    weight: 0.1\n    period: {min: 1, max: 1}\n"
         "    restart: {max: " +
         std::to_string(fault.restart_max) + ", backoff_s: 0.05}\n" + fault.extra +
         "    params:\n      how: " + fault.how +
         "\n      on_frame: " + std::to_string(kFaultFrame) +
         "\n      repeat: " + (fault.repeat ? "true" : "false") + "\n";
}

struct Outcome {  // NOLINT(bugprone-exception-escape): nlohmann::json's implicit members
  monocle::test::HostRun run;
  std::vector<nlohmann::json> lines;
  nlohmann::json faulty;  // the faulty agent's summary entry
  std::vector<nlohmann::json> messages;
};

Outcome run_with(const Fault& fault, const std::string& schedule) {
  const TempDir dir;
  write_text(dir / "ontology.yaml", ontology_for(fault, schedule));
  Outcome outcome;
  outcome.run = run_host(
      {"run", "--config", (dir / "ontology.yaml").string(), "--source",
       (kSample / "video.avi").string(), "--imu", (kSample / "imu.csv").string(), "--camera",
       (kSample / "camera.yaml").string(), "--plugin-path", faulty_folder(), "--max-frames",
       std::to_string(kFrames), "--out", (dir / "out.jsonl").string(), "--summary",
       (dir / "summary.json").string(), "--messages", (dir / "messages.jsonl").string(),
       // A memory blow-up: 3 fps makes the call's deadline 6.7 s (20 periods), so
       // the cap, not the deadline, stops it even where touching pages is slow.
       "--fps", fault.how == "memory" ? "3" : "15"});
  if (std::filesystem::exists(dir / "out.jsonl"))
    outcome.lines = read_json_lines(dir / "out.jsonl");
  if (std::filesystem::exists(dir / "summary.json")) {
    const nlohmann::json summary =
        nlohmann::json::parse(monocle::test::read_text(dir / "summary.json"));
    for (const auto& agent : summary.at("agents")) {
      if (agent.at("id") == "test_faulty") outcome.faulty = agent;
    }
  }
  if (std::filesystem::exists(dir / "messages.jsonl")) {
    outcome.messages = read_json_lines(dir / "messages.jsonl");
  }
  return outcome;
}

// Every frame has its decision, and the real agents kept answering after
// the fault: each of them estimated on some frame after it.
void expect_the_others_went_on(const Outcome& outcome) {
  ASSERT_EQ(outcome.lines.size(), static_cast<size_t>(kFrames)) << outcome.run.err;
  for (size_t i = 0; i < outcome.lines.size(); ++i) {
    const auto& line = outcome.lines[i];
    EXPECT_EQ(line.at("frame").get<size_t>(), i);
    const std::string decision = line.at("decision").get<std::string>();
    EXPECT_TRUE(decision == "obstacle" || decision == "clear" || decision == "unknown");
  }
  for (const char* id : kRealAgents) {
    int ran_after = 0;
    for (size_t i = kFaultFrame + 1; i < outcome.lines.size(); ++i) {
      ran_after += outcome.lines[i].at("agents").at(id).at("ran").get<bool>() ? 1 : 0;
    }
    EXPECT_GT(ran_after, 0) << id << " stopped estimating after the fault";
  }
}

int messages_about(const Outcome& outcome, const std::string& concept_name,
                   const std::string& needle) {
  int count = 0;
  for (const auto& message : outcome.messages) {
    if (message.at("concept") == concept_name &&
        message.at("content").get<std::string>().find(needle) != std::string::npos) {
      ++count;
    }
  }
  return count;
}

class IsolationFaults : public ::testing::TestWithParam<std::string> {};

TEST_P(IsolationFaults, ACrashOnceIsRestartedAndTheAgentCarriesOn) {
  const Outcome outcome =
      run_with(Fault{.how = "crash", .restart_max = 3, .extra = {}}, GetParam());
  ASSERT_EQ(outcome.run.exit_code, 0) << outcome.run.err;
  expect_the_others_went_on(outcome);
  EXPECT_EQ(outcome.faulty.at("restarts"), 1);
  EXPECT_EQ(outcome.faulty.at("failures"), 1);
  EXPECT_FALSE(outcome.faulty.at("quarantined").get<bool>());
  // The new runner answers again from the next frame on.
  EXPECT_TRUE(outcome.lines.back().at("agents").at("test_faulty").at("ran").get<bool>());
  EXPECT_EQ(outcome.lines[kFaultFrame].at("agents").at("test_faulty").at("ran"), false);
  // The message space says which plugin and why, then that it is back.
  EXPECT_EQ(messages_about(outcome, "restart", "monocle_agent_test_faulty.so"), 2);
  EXPECT_EQ(messages_about(outcome, "restart", "SIGSEGV"), 1);
  EXPECT_NE(outcome.run.err.find("SIGSEGV"), std::string::npos) << outcome.run.err;
}

TEST_P(IsolationFaults, RepeatedCrashesAreQuarantinedAfterRestartMax) {
  const Outcome outcome =
      run_with(Fault{.how = "crash", .repeat = true, .restart_max = 2, .extra = {}}, GetParam());
  ASSERT_EQ(outcome.run.exit_code, 0) << outcome.run.err;
  expect_the_others_went_on(outcome);
  EXPECT_EQ(outcome.faulty.at("restarts"), 2);
  EXPECT_EQ(outcome.faulty.at("failures"), 3);
  EXPECT_TRUE(outcome.faulty.at("quarantined").get<bool>());
  const std::string reason = outcome.faulty.at("quarantine_reason").get<std::string>();
  EXPECT_NE(reason.find("SIGSEGV"), std::string::npos) << reason;
  EXPECT_NE(reason.find("restart.max 2 used up"), std::string::npos) << reason;
  EXPECT_EQ(messages_about(outcome, "quarantine", "monocle_agent_test_faulty.so"), 1);
  for (size_t i = kFaultFrame; i < outcome.lines.size(); ++i) {
    EXPECT_NE(outcome.lines[i].at("agent"), "test_faulty") << "frame " << i;
  }
}

TEST_P(IsolationFaults, AHangIsStoppedAtItsDeadlineAndQuarantined) {
  const Outcome outcome = run_with(Fault{.how = "hang", .restart_max = 0, .extra = {}}, GetParam());
  ASSERT_EQ(outcome.run.exit_code, 0) << outcome.run.err;
  expect_the_others_went_on(outcome);
  EXPECT_EQ(outcome.faulty.at("restarts"), 0);
  EXPECT_TRUE(outcome.faulty.at("quarantined").get<bool>());
  const std::string reason = outcome.faulty.at("quarantine_reason").get<std::string>();
  EXPECT_NE(reason.find("hang: no answer from process()"), std::string::npos) << reason;
}

TEST_P(IsolationFaults, AMemoryBlowUpIsStoppedAtItsCap) {
  const Outcome outcome = run_with(
      Fault{.how = "memory", .restart_max = 0, .extra = "    memory_limit_mb: 128\n"}, GetParam());
  ASSERT_EQ(outcome.run.exit_code, 0) << outcome.run.err;
  expect_the_others_went_on(outcome);
  EXPECT_TRUE(outcome.faulty.at("quarantined").get<bool>());
  const std::string reason = outcome.faulty.at("quarantine_reason").get<std::string>();
  EXPECT_NE(reason.find("over memory_limit_mb 128"), std::string::npos) << reason;
}

INSTANTIATE_TEST_SUITE_P(BothSchedules, IsolationFaults,
                         ::testing::Values("adaptive", "all-threads"), [](const auto& test_param) {
                           return test_param.param == "adaptive" ? std::string("adaptive")
                                                                 : std::string("all_threads");
                         });

// What process isolation is for: in process, the same null dereference is
// the host's own crash. The decisions written before it are kept (each line
// is flushed as written); there is no summary.
TEST(IsolationFaultsInProcess, ACrashTakesTheHostDownKeepingTheLinesWritten) {
  const TempDir dir;
  write_text(
      dir / "ontology.yaml",
      ontology_for(Fault{.how = "crash", .isolation = "in_process", .extra = {}}, "adaptive"));
  const auto run =
      run_host({"run", "--config", (dir / "ontology.yaml").string(), "--source",
                (kSample / "video.avi").string(), "--plugin-path", faulty_folder(), "--max-frames",
                std::to_string(kFrames), "--out", (dir / "out.jsonl").string(), "--summary",
                (dir / "summary.json").string()});
  EXPECT_EQ(run.exit_code, 128 + 11) << run.err;  // SIGSEGV
  EXPECT_EQ(read_json_lines(dir / "out.jsonl").size(), static_cast<size_t>(kFaultFrame));
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json") &&
               !monocle::test::read_text(dir / "summary.json").empty());
}

}  // namespace
