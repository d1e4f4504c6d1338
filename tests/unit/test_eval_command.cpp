// `monocle eval` end to end: the real binary, the test agent through the ABI,
// clips and labels the test controls, the report's numbers checked exactly.
#include "host_process.hpp"
#include "labelled_clips.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

using monocle::test::read_text;
using monocle::test::run_host;
using monocle::test::TempDir;
using monocle::test::write_text;

constexpr int kFrames = monocle::test::kLabelledClipFrames;
const auto& write_video = monocle::test::write_dark_bright_video;
const auto& write_labels = monocle::test::write_obstacle_labels;

constexpr const char* kOntology = R"(version: 1
agents:
  test_good:
    params:
      dark_below: 100
      confidence: 0.7
)";

struct EvalFixture : ::testing::Test {
  TempDir dir;
  void SetUp() override {
    write_text(dir / "ontology.yaml", kOntology);
    write_video(dir / "dark.avi", [](int) { return true; });
    write_video(dir / "bright.avi", [](int) { return false; });
    write_video(dir / "half.avi", [](int i) { return i < kFrames / 2; });
    write_labels(dir / "dark.csv", [](int) { return 1; });
    write_labels(dir / "bright.csv", [](int) { return 0; });
    // Wrong on purpose: frames 5..19 claimed obstacle, the clip is dark on 0..9.
    write_labels(dir / "shifted.csv", [](int i) { return i >= 5 ? 1 : 0; });
  }
  [[nodiscard]] monocle::test::HostRun eval(const std::string& manifest,
                                            const std::vector<std::string>& extra = {}) const {
    write_text(dir / "manifest.yaml", manifest);
    std::vector<std::string> args{"eval",
                                  "--manifest",
                                  (dir / "manifest.yaml").string(),
                                  "--out",
                                  (dir / "out").string(),
                                  "--config",
                                  (dir / "ontology.yaml").string(),
                                  "--plugin-path",
                                  std::string(MONOCLE_TEST_PLUGIN_DIR) + "/good"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_host(args);
  }
  [[nodiscard]] nlohmann::json report() const {
    return nlohmann::json::parse(read_text(dir / "out" / "report.json"));
  }
};

TEST_F(EvalFixture, MatchingLabelsScorePerfectly) {
  const auto run = eval(
      "clips:\n  - name: dark\n    source: dark.avi\n    labels: dark.csv\n"
      "  - name: bright\n    source: bright.avi\n    labels: bright.csv\n");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = report();
  EXPECT_EQ(json.at("modes"), nlohmann::json({"adaptive", "only:test_good", "all-threads"}));
  const auto& dark = json.at("clips").at(0).at("modes");
  for (const char* mode : {"adaptive", "only:test_good", "all-threads"}) {
    SCOPED_TRACE(mode);
    const auto& m = dark.at(mode).at("metrics");
    EXPECT_EQ(m.at("true_positives"), kFrames);
    EXPECT_DOUBLE_EQ(m.at("f1").get<double>(), 1.0);
    EXPECT_TRUE(m.at("detected").get<bool>());
    EXPECT_EQ(dark.at(mode).at("frames"), kFrames);
    EXPECT_GT(dark.at(mode).at("cpu_ms_per_frame").get<double>(), 0.0);
    // The agent reports TTC 1.5 s on dark frames; the labels give none.
    EXPECT_EQ(m.at("ttc_frames"), 0);
  }
  const auto& bright = json.at("clips").at(1).at("modes").at("adaptive").at("metrics");
  EXPECT_EQ(bright.at("true_negatives"), kFrames);
  EXPECT_DOUBLE_EQ(bright.at("false_alarm_rate").get<double>(), 0.0);
  EXPECT_TRUE(bright.at("detected").get<bool>());
  EXPECT_TRUE(bright.at("f1").is_null());  // no positives, none reported
  const auto& overall = json.at("overall");
  EXPECT_EQ(overall.at("system_detected"), 2);
  EXPECT_EQ(overall.at("best_single_detected"), 2);
  EXPECT_DOUBLE_EQ(overall.at("improvement_over_best_single").get<double>(), 0.0);
  EXPECT_TRUE(overall.at("cpu_saving").is_number());
  // Decisions, pictures and the Markdown report are written beside it.
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "dark.adaptive.jsonl"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "dark.only-test_good.jsonl"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "dark.confidence.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "bright.contact.jpg"));
  // The reliability diagram of each agent's confidence, pooled over the clips.
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "reliability.test_good.png"));
  EXPECT_NE(read_text(dir / "out" / "report.md").find("| **detected** | **2 / 2** |"),
            std::string::npos);
}

TEST_F(EvalFixture, WrongLabelsGiveTheExpectedPrecisionAndRecall) {
  const auto run = eval("clips:\n  - name: half\n    source: half.avi\n    labels: shifted.csv\n",
                        {"--modes", "all-threads", "--no-pictures"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // all-threads runs the agent on every frame (adaptive may carry a result
  // over a frame or two, which moves the edges).
  const auto json = report();
  const auto& m = json.at("clips").at(0).at("modes").at("all-threads").at("metrics");
  // Reported 0..9, truth 5..19: TP 5..9, FP 0..4, FN 10..19, no TN.
  EXPECT_EQ(m.at("true_positives"), 5);
  EXPECT_EQ(m.at("false_positives"), 5);
  EXPECT_EQ(m.at("false_negatives"), 10);
  EXPECT_EQ(m.at("true_negatives"), 0);
  EXPECT_DOUBLE_EQ(m.at("precision").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(m.at("recall").get<double>(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.at("f1").get<double>(), 0.4);
  EXPECT_FALSE(m.at("detected").get<bool>());
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "half.confidence.png"));
}

TEST_F(EvalFixture, AbsentSourceIsSkippedWithANote) {
  const auto run = eval(
      "clips:\n  - name: gone\n    source: nowhere.avi\n  - name: dark\n    source: dark.avi\n"
      "    labels: dark.csv\n",
      {"--modes", "adaptive", "--no-pictures"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = report();
  EXPECT_NE(json.at("clips").at(0).at("skipped").get<std::string>().find("does not exist"),
            std::string::npos);
  EXPECT_TRUE(json.at("clips").at(1).at("skipped").is_null());
  EXPECT_NE(read_text(dir / "out" / "report.md").find("Skipped: source"), std::string::npos);
}

// A manifest that measured nothing (the generated suite not made yet, the
// real clips absent) is an error, not an empty report that reads like a result.
TEST_F(EvalFixture, EveryClipMissingIsAnError) {
  const auto run = eval(
      "clips:\n  - name: gone\n    source: nowhere.avi\n"
      "  - name: also_gone\n    source: elsewhere.avi\n",
      {"--modes", "adaptive", "--no-pictures"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("error: none of its 2 clips could be run"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("scenegen"), std::string::npos) << run.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "report.md"));  // still written
}

TEST_F(EvalFixture, ManifestErrorsExitNonZeroWithFileAndLine) {
  const auto run = eval("clips:\n  - name: dark\n    source: dark.avi\n    lables: dark.csv\n");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(
      run.err.find((dir / "manifest.yaml").string() + ":4:5: error: unknown clip key 'lables'"),
      std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "report.json"));
}

TEST_F(EvalFixture, BadLabelsAndModesAreInputErrors) {
  write_text(dir / "broken.csv", "frame,obstacle,distance_m,ttc_s\n0,2,,\n");
  auto run = eval("clips:\n  - name: dark\n    source: dark.avi\n    labels: broken.csv\n");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("broken.csv:2: error: obstacle must be 1, 0 or empty"), std::string::npos)
      << run.err;
  run = eval("clips:\n  - name: dark\n    source: dark.avi\n", {"--modes", "only:nobody"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("no active agent 'nobody'"), std::string::npos) << run.err;
}

// --log-level is the eval's own (default warn): the ontology's host.log_level
// does not override it, either way.
TEST_F(EvalFixture, LogLevelOptionWinsOverTheOntologys) {
  const std::string clip = "clips:\n  - name: dark\n    source: dark.avi\n";
  write_text(dir / "ontology.yaml", std::string(kOntology) + "host:\n  log_level: error\n");
  auto run = eval(clip, {"--modes", "adaptive", "--no-pictures", "--log-level", "info"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("[info] eval: dark / adaptive"), std::string::npos) << run.err;
  write_text(dir / "ontology.yaml", std::string(kOntology) + "host:\n  log_level: info\n");
  run = eval(clip, {"--modes", "adaptive", "--no-pictures"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err.find("[info]"), std::string::npos) << run.err;
}

}  // namespace
