// The fault battery (docs/reliability.md, "The faults, in and out of
// process"): tests/plugins/faulty_agent.cpp, built against sdk/ alone, and a
// raw-ABI plugin that throws across the C ABI, each beside the three real
// agents on the bundled sample, through the real binary, under both
// schedules and both isolation modes. Each row asserts what the docs say of
// that fault: the run finishes, every decision line is valid JSON, the real
// agents keep answering after it, and the summary or the log names it.
// (A crash and a memory blow-up: test_isolation_faults.cpp.)
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <sstream>
#include <string>
#include <tuple>

namespace {

using monocle::test::read_json_lines;
using monocle::test::read_text;
using monocle::test::run_host;
using monocle::test::TempDir;
using monocle::test::write_text;

const std::filesystem::path kSample =
    std::filesystem::path(MONOCLE_SOURCE_DIR) / "tests" / "data" / "sample";
constexpr int kFrames = 40;
constexpr int kFaultFrame = 10;
constexpr int kSampleHeight = 240;
const char* const kRealAgents[] = {"optical_flow", "appearance_variation", "floor_detection"};

struct Outcome {  // NOLINT(bugprone-exception-escape): nlohmann::json's implicit members
  monocle::test::HostRun run;
  std::vector<nlohmann::json> lines;
  nlohmann::json summary;
  nlohmann::json faulty;  // the faulty agent's summary entry
  std::vector<nlohmann::json> messages;
};

struct Row {
  std::string name;   // the test's name
  std::string agent;  // the faulty agent's id
  std::string how;    // test_faulty's 'how'
  bool repeat = false;
  std::string extra;  // more keys of its entry
  // What the docs say, per isolation mode.
  std::function<void(const Outcome&, bool out_of_process)> expect;
};

std::string ontology_for(const Row& row, const std::string& schedule,
                         const std::string& isolation) {
  std::ostringstream text;
  text << "version: 1\nhost:\n  schedule: " << schedule << "\n  isolation: " << isolation
       << "\n  quarantine_after: 5\nagents:\n  optical_flow: {}\n  appearance_variation: {}\n"
          "  floor_detection: {}\n  "
       << row.agent << ":\n    weight: 0.1\n    period: {min: 1, max: 1}\n"
       << "    restart: {max: 1, backoff_s: 0.05}\n"
       << row.extra;
  if (row.agent == "test_faulty") {
    text << "    params:\n      how: " << row.how << "\n      on_frame: " << kFaultFrame
         << "\n      repeat: " << (row.repeat ? "true" : "false") << "\n";
  }
  return text.str();
}

Outcome run_row(const Row& row, const std::string& schedule, const std::string& isolation) {
  const TempDir dir;
  write_text(dir / "ontology.yaml", ontology_for(row, schedule, isolation));
  Outcome outcome;
  outcome.run =
      run_host({"run", "--config", (dir / "ontology.yaml").string(), "--source",
                (kSample / "video.avi").string(), "--imu", (kSample / "imu.csv").string(),
                "--camera", (kSample / "camera.yaml").string(), "--plugin-path",
                std::string(MONOCLE_TEST_PLUGIN_DIR) + "/faulty", "--plugin-path",
                std::string(MONOCLE_TEST_PLUGIN_DIR) + "/raw_throwing", "--max-frames",
                std::to_string(kFrames), "--out", (dir / "out.jsonl").string(), "--summary",
                (dir / "summary.json").string(), "--messages", (dir / "messages.jsonl").string(),
                // Memory rows: 3 fps makes a runner's call deadline 6.7 s (20 periods), so
                // the cap, not the deadline, stops it even where touching pages is slow.
                "--fps", row.how == "big_alloc" ? "3" : "15"});
  if (std::filesystem::exists(dir / "out.jsonl")) {
    outcome.lines = read_json_lines(dir / "out.jsonl");
  }
  if (std::filesystem::exists(dir / "summary.json")) {
    outcome.summary = nlohmann::json::parse(read_text(dir / "summary.json"));
    for (const auto& agent : outcome.summary.at("agents")) {
      if (agent.at("id") == row.agent) outcome.faulty = agent;
    }
  }
  if (std::filesystem::exists(dir / "messages.jsonl")) {
    outcome.messages = read_json_lines(dir / "messages.jsonl");
  }
  return outcome;
}

// What every row shares: a complete run, a decision per frame, the real
// agents estimating after the fault, and a summary.
void expect_a_complete_run(const Outcome& outcome) {
  ASSERT_EQ(outcome.run.exit_code, 0) << outcome.run.err;
  ASSERT_EQ(outcome.lines.size(), static_cast<size_t>(kFrames)) << outcome.run.err;
  for (size_t i = 0; i < outcome.lines.size(); ++i) {
    EXPECT_EQ(outcome.lines[i].at("frame").get<size_t>(), i);
  }
  for (const char* id : kRealAgents) {
    int ran_after = 0;
    for (size_t i = kFaultFrame + 1; i < outcome.lines.size(); ++i) {
      ran_after += outcome.lines[i].at("agents").at(id).at("ran").get<bool>() ? 1 : 0;
    }
    EXPECT_GT(ran_after, 0) << id << " stopped estimating after the fault";
  }
  ASSERT_TRUE(outcome.faulty.is_object()) << "no summary entry for the faulty agent";
}

std::string quarantine_reason(const Outcome& outcome) {
  return outcome.faulty.at("quarantine_reason").get<std::string>();
}

bool contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

const std::vector<Row>& rows() {
  static const std::vector<Row> table = {
      {"Throw", "test_faulty", "throw", false, "",
       [](const Outcome& outcome, bool /*out_of_process*/) {
         expect_a_complete_run(outcome);
         EXPECT_EQ(outcome.faulty.at("failures"), 1);
         EXPECT_FALSE(outcome.faulty.at("quarantined").get<bool>());
         EXPECT_TRUE(contains(outcome.run.err, "the faulty agent threw on purpose"))
             << outcome.run.err;
       }},
      {"ErrorStatus", "test_faulty", "error", true, "",
       [](const Outcome& outcome, bool /*out_of_process*/) {
         expect_a_complete_run(outcome);
         EXPECT_TRUE(outcome.faulty.at("quarantined").get<bool>());
         EXPECT_TRUE(contains(quarantine_reason(outcome), "5 consecutive failures"))
             << quarantine_reason(outcome);
         EXPECT_TRUE(contains(quarantine_reason(outcome), "the faulty agent failed on purpose"));
       }},
      {"ExceptionAcrossTheRawAbi", "test_raw_throwing", "", false, "",
       [](const Outcome& outcome, bool /*out_of_process*/) {
         expect_a_complete_run(outcome);
         EXPECT_TRUE(outcome.faulty.at("quarantined").get<bool>());
         EXPECT_TRUE(contains(quarantine_reason(outcome),
                              "a C++ exception escaped process() across the C ABI: raw plugin "
                              "threw across the C ABI"))
             << quarantine_reason(outcome);
       }},
      {"Hang", "test_faulty", "hang", false, "",
       [](const Outcome& outcome, bool out_of_process) {
         expect_a_complete_run(outcome);
         EXPECT_TRUE(outcome.faulty.at("quarantined").get<bool>() || out_of_process);
         EXPECT_GE(outcome.faulty.at("failures").get<int>(), 1);
         if (out_of_process) {
           EXPECT_EQ(outcome.faulty.at("restarts"), 1);  // restart.max 1: then it answers again
         } else {
           EXPECT_TRUE(contains(quarantine_reason(outcome),
                                "hang: no answer from its work on "
                                "frame 10"))
               << quarantine_reason(outcome);
           EXPECT_TRUE(contains(outcome.run.err, "exiting without unloading plugins"));
         }
       }},
      {"NanInfiniteAndNegativeNumbers", "test_raw_throwing", "", false,
       "    params: {how: bad_numbers}\n",
       [](const Outcome& outcome, bool /*out_of_process*/) {
         expect_a_complete_run(outcome);
         // A confidence check outside [0, 1] is a failed call (every other
         // frame, so never five in a row); a result's NaN confidence is 0 and
         // its meaningless answers are dropped: it never decides.
         EXPECT_EQ(outcome.faulty.at("failures"), kFrames / 2);
         EXPECT_FALSE(outcome.faulty.at("quarantined").get<bool>());
         for (const auto& line : outcome.lines) {
           EXPECT_NE(line.at("agent"), "test_raw_throwing") << line.dump();
           const auto& entry = line.at("agents").at("test_raw_throwing");
           if (!entry.at("ran").get<bool>()) continue;
           EXPECT_EQ(entry.at("confidence"), 0.0) << entry.dump();
           EXPECT_FALSE(entry.contains("distance_m")) << entry.dump();
           EXPECT_TRUE(entry.at("ttc_s").is_null()) << entry.dump();
           EXPECT_FALSE(entry.contains("foe")) << entry.dump();
         }
       }},
      {"RegionOutsideTheImage", "test_faulty", "region_outside", true, "",
       [](const Outcome& outcome, bool /*out_of_process*/) {
         expect_a_complete_run(outcome);
         EXPECT_EQ(outcome.faulty.at("failures"), 0);
         // Cut to the image; nothing left of it: no region at all.
         for (size_t i = kFaultFrame; i < outcome.lines.size(); ++i) {
           const auto& entry = outcome.lines[i].at("agents").at("test_faulty");
           if (i % 2 == 0) {
             EXPECT_FALSE(entry.contains("region")) << "frame " << i << ": " << entry.dump();
           } else {
             ASSERT_TRUE(entry.contains("region")) << "frame " << i << ": " << entry.dump();
             EXPECT_EQ(entry.at("region"), nlohmann::json({0, 0, 50, kSampleHeight}));
           }
         }
       }},
      {"TwoGibAllocation", "test_faulty", "big_alloc", false, "    memory_limit_mb: 128\n",
       [](const Outcome& outcome, bool out_of_process) {
         expect_a_complete_run(outcome);
         if (out_of_process) {
           EXPECT_EQ(outcome.faulty.at("restarts"), 1);
           EXPECT_TRUE(contains(outcome.run.err, "over memory_limit_mb 128")) << outcome.run.err;
         } else {
           EXPECT_EQ(outcome.faulty.at("failures"), 0);
           EXPECT_GE(outcome.summary.at("peak_rss_kib").get<int64_t>(), int64_t{160} << 10);
         }
       }},
      {"OneMegabyteLogLine", "test_faulty", "log_flood", false, "",
       [](const Outcome& outcome, bool /*out_of_process*/) {
         expect_a_complete_run(outcome);
         EXPECT_TRUE(contains(outcome.run.err, "more bytes cut")) << outcome.run.err.size();
         std::istringstream lines(outcome.run.err);
         for (std::string line; std::getline(lines, line);) {
           EXPECT_LT(line.size(), 8192U) << line.substr(0, 100);
         }
       }},
      {"ForgedLogLineEscapesAndInvalidUtf8", "test_faulty", "bad_text", false, "",
       [](const Outcome& outcome, bool /*out_of_process*/) {
         expect_a_complete_run(outcome);
         EXPECT_FALSE(contains(outcome.run.err, "\x1b[31m"));
         EXPECT_FALSE(contains(outcome.run.err, "\xff"));
         EXPECT_FALSE(contains(outcome.run.err, "\n[00:00:00.000] [error] forged"));
         EXPECT_TRUE(contains(outcome.run.err,
                              "looks fine\\n[00:00:00.000] [error] forged host line "
                              "\\x1b[31mred\\x1b[0m \\xff\\xfe end"))
             << outcome.run.err;
         int posted = 0;
         for (const auto& message : outcome.messages) {
           if (message.at("concept") != "bad_text") continue;
           ++posted;
           EXPECT_TRUE(contains(message.at("content").get<std::string>(), "\\x1b[31mred"));
         }
         EXPECT_EQ(posted, 1);
       }},
      {"ThreadCallingTheHostAfterDestroy", "test_faulty", "after_destroy", false, "",
       [](const Outcome& outcome, bool /*out_of_process*/) {
         expect_a_complete_run(outcome);
         EXPECT_EQ(outcome.faulty.at("failures"), 0);
       }},
  };
  return table;
}

using Case = std::tuple<size_t, std::string, std::string>;  // row, schedule, isolation

class FaultBattery : public ::testing::TestWithParam<Case> {};

TEST_P(FaultBattery, TheRunFinishesAsDocumented) {
  const auto& [index, schedule, isolation] = GetParam();
  const Row& row = rows().at(index);
  const Outcome outcome = run_row(row, schedule, isolation);
  row.expect(outcome, isolation == "process");
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  const auto& [index, schedule, isolation] = info.param;
  return rows().at(index).name + "_" + (schedule == "adaptive" ? "adaptive" : "all_threads") + "_" +
         isolation;
}

INSTANTIATE_TEST_SUITE_P(Rows, FaultBattery,
                         ::testing::Combine(::testing::Range<size_t>(0, 10),
                                            ::testing::Values("adaptive", "all-threads"),
                                            ::testing::Values("in_process", "process")),
                         case_name);

// Plugins that cannot be loaded, beside the real agents: not enabled, they
// cost a warning at most and the run goes on; enabled, the run does not
// start (exit 2), naming the ontology's line and the file and why.
struct LoadingFault {
  std::string name;
  std::string folder;  // under the test plugin folder
  std::string id;      // the agent the ontology enables
  std::string said;    // what the error says
};

class LoadingFaults : public ::testing::TestWithParam<LoadingFault> {};

TEST_P(LoadingFaults, BesideTheRealAgentsTheyAreHarmlessUntilEnabled) {
  const LoadingFault& fault = GetParam();
  const std::string folder = std::string(MONOCLE_TEST_PLUGIN_DIR) + "/" + fault.folder;
  const TempDir dir;
  const std::vector<std::string> run = {"run",
                                        "--source",
                                        (kSample / "video.avi").string(),
                                        "--camera",
                                        (kSample / "camera.yaml").string(),
                                        "--imu",
                                        (kSample / "imu.csv").string(),
                                        "--plugin-path",
                                        folder,
                                        "--max-frames",
                                        "3",
                                        "--out",
                                        (dir / "out.jsonl").string()};
  const auto harmless = run_host(run);  // the shipped ontology: the three real agents
  EXPECT_EQ(harmless.exit_code, 0) << harmless.err;
  EXPECT_EQ(read_json_lines(dir / "out.jsonl").size(), 3U);

  write_text(dir / "ontology.yaml",
             "version: 1\nagents:\n  optical_flow: {}\n  " + fault.id + ": {}\n");
  std::vector<std::string> enabled = run;
  enabled.insert(enabled.begin() + 1, {"--config", (dir / "ontology.yaml").string()});
  const auto refused = run_host(enabled);
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_TRUE(contains(refused.err,
                       "ontology.yaml:4:3: error: no plugin provides agent '" + fault.id + "'"))
      << refused.err;
  EXPECT_TRUE(contains(refused.err, fault.said)) << refused.err;
}

INSTANTIATE_TEST_SUITE_P(
    Files, LoadingFaults,
    ::testing::Values(LoadingFault{"RefusesTheAbi", "abi", "refuses_abi",
                                   "monocle_agent_refuses_abi.so: speaks another ABI version"},
                      LoadingFault{"AnswersAbi99", "abi", "answers_abi_99",
                                   "the plugin answered ABI 99"},
                      LoadingFault{"MissingFunctions", "missing_functions", "missing_functions",
                                   "lacks required functions: NULL entries: process, last_error"},
                      LoadingFault{"TextFileNamedSo", "garbage", "garbage",
                                   "monocle_agent_garbage.so: error: cannot be loaded"},
                      LoadingFault{"UndefinedSymbol", "undefined", "undefined_symbol",
                                   "undefined symbol: monocle_symbol_that_does_not_exist"},
                      LoadingFault{"NoEntryPoint", "no_entry", "not_a_plugin",
                                   "does not export monocle_agent_entry_v1"}),
    [](const auto& test_param) { return test_param.param.name; });

TEST(FaultBatteryTable, CoversEveryRow) {
  EXPECT_EQ(rows().size(), 10U);  // the Range above
}

}  // namespace
