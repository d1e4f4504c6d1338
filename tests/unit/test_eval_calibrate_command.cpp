// `monocle calibrate-confidence` end to end: the real binary and the test
// agent through the ABI on clips and labels the test controls; the file it
// writes accepted by the ontology, its numbers checked against the share of
// right answers counted by hand, and `monocle eval` refusing to score a clip
// with a calibration fitted on it.
#include "host_process.hpp"
#include "labelled_clips.hpp"

#include "monocle/ontology/confidence_calibration.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

using monocle::test::read_text;
using monocle::test::run_host;
using monocle::test::TempDir;
using monocle::test::write_text;

constexpr int kFrames = monocle::test::kLabelledClipFrames;
const auto& write_video = monocle::test::write_dark_bright_video;
const auto& write_labels = monocle::test::write_obstacle_labels;

// Train: the agent is right on every frame of 'dark' and 'bright', and on 5
// of the 20 frames of 'half' (dark 0..9, labelled obstacle from frame 5 on):
// 45 right answers of 60, whatever the clip, at the one confidence 0.7.
constexpr const char* kManifest = R"(clips:
  - {name: dark, source: dark.avi, labels: dark.csv, set: train}
  - {name: bright, source: bright.avi, labels: bright.csv, set: train}
  - {name: half, source: half.avi, labels: shifted.csv, set: train}
  - {name: held_back, source: dark.avi, labels: dark.csv, set: report}
)";

std::string ontology(const std::string& arbiter, const std::string& calibration) {
  std::string text = "version: 1\nhost:\n  arbiter: " + arbiter + "\n";
  if (!calibration.empty()) text += "  calibration: " + calibration + "\n";
  return text + "agents:\n  test_good:\n    params: {dark_below: 100, confidence: 0.7}\n";
}

struct CalibrateCommand : ::testing::Test {
  TempDir dir;
  const std::string plugins = std::string(MONOCLE_TEST_PLUGIN_DIR) + "/good";
  void SetUp() override {
    write_text(dir / "plain.yaml", ontology("most_confident", ""));
    write_text(dir / "manifest.yaml", kManifest);
    write_video(dir / "dark.avi", [](int) { return true; });
    write_video(dir / "bright.avi", [](int) { return false; });
    write_video(dir / "half.avi", [](int i) { return i < kFrames / 2; });
    write_labels(dir / "dark.csv", [](int) { return 1; });
    write_labels(dir / "bright.csv", [](int) { return 0; });
    write_labels(dir / "shifted.csv", [](int i) { return i >= 5 ? 1 : 0; });
  }
  monocle::test::HostRun calibrate(const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{"calibrate-confidence",
                                  "--manifest",
                                  (dir / "manifest.yaml").string(),
                                  "--out",
                                  (dir / "calibration.yaml").string(),
                                  "--config",
                                  (dir / "plain.yaml").string(),
                                  "--plugin-path",
                                  plugins,
                                  "--least-samples",
                                  "20",
                                  "--least-bin",
                                  "5"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_host(args);
  }
  monocle::test::HostRun eval(const std::string& config, const std::string& set,
                              const std::string& modes) {
    return run_host({"eval", "--manifest", (dir / "manifest.yaml").string(), "--out",
                     (dir / ("out-" + set)).string(), "--config", config, "--plugin-path", plugins,
                     "--set", set, "--modes", modes, "--no-pictures"});
  }
};

TEST_F(CalibrateCommand, FitsTheMeasuredShareRightAndTheOntologyAcceptsTheFile) {
  const monocle::test::HostRun run = calibrate({"--set", "train"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("fitted on 3 clip(s)"), std::string::npos) << run.err;

  const monocle::ConfidenceCalibration file =
      monocle::load_confidence_calibration(dir / "calibration.yaml", "the test");
  EXPECT_EQ(file.fitted_on, (std::vector<std::string>{"dark", "bright", "half"}));
  const monocle::AgentCalibration* agent = file.find("test_good");
  ASSERT_NE(agent, nullptr);
  EXPECT_EQ(agent->version, "1.0.0");
  EXPECT_NEAR(agent->probability_right(true, 0.7), 0.75, 0.02);
  EXPECT_NEAR(agent->probability_right(false, 0.7), 0.75, 0.02);
  EXPECT_NE(file.command.find("--set train"), std::string::npos);

  // The ontology takes it, and the calibrated arbiter reports 45 right of 60.
  write_text(dir / "calibrated.yaml", ontology("calibrated", "calibration.yaml"));
  const monocle::test::HostRun check =
      run_host({"check", "--config", (dir / "calibrated.yaml").string(), "--plugin-path", plugins});
  EXPECT_EQ(check.exit_code, 0) << check.err;
  const monocle::test::HostRun decided =
      run_host({"run", "--source", (dir / "dark.avi").string(), "--config",
                (dir / "calibrated.yaml").string(), "--plugin-path", plugins, "--out",
                (dir / "decisions.jsonl").string()});
  ASSERT_EQ(decided.exit_code, 0) << decided.err;
  std::istringstream lines(read_text(dir / "decisions.jsonl"));
  std::string first;
  std::getline(lines, first);
  const nlohmann::json line = nlohmann::json::parse(first);
  EXPECT_EQ(line["why"]["arbiter"], "calibrated");
  EXPECT_NEAR(line["agents"]["test_good"]["calibrated_confidence"].get<double>(), 0.75, 0.02);
  EXPECT_NEAR(line["confidence"].get<double>(), 0.75, 0.02);
}

TEST_F(CalibrateCommand, EvalRefusesToScoreAClipWithACalibrationFittedOnIt) {
  ASSERT_EQ(calibrate().exit_code, 0);  // every set: held_back is fitted on too
  write_text(dir / "fused.yaml", ontology("fused", "calibration.yaml"));
  const monocle::test::HostRun refused = eval((dir / "fused.yaml").string(), "report", "adaptive");
  EXPECT_EQ(refused.exit_code, 2) << refused.err;  // its one clip skipped: nothing measured
  const std::string report = read_text(dir / "out-report" / "report.json");
  EXPECT_NE(report.find("was fitted on this clip"), std::string::npos) << report;

  // The agent alone gives its own answers, calibration or not: it is scored,
  // and only the calibrated mode is withheld.
  const monocle::test::HostRun partly =
      eval((dir / "fused.yaml").string(), "report", "adaptive,only:test_good");
  EXPECT_EQ(partly.exit_code, 0) << partly.err;
  const nlohmann::json partial =
      nlohmann::json::parse(read_text(dir / "out-report" / "report.json"));
  EXPECT_TRUE(partial["clips"][0]["modes"].contains("only:test_good"));
  EXPECT_FALSE(partial["clips"][0]["modes"].contains("adaptive"));
  EXPECT_EQ(partial["clips"][0]["withheld"]["modes"], nlohmann::json::array({"adaptive"}));

  // Fitted on the train set only, the report set is scored.
  ASSERT_EQ(calibrate({"--set", "train"}).exit_code, 0);
  const monocle::test::HostRun scored =
      eval((dir / "fused.yaml").string(), "report", "arbiter:most_confident,arbiter:fused");
  EXPECT_EQ(scored.exit_code, 0) << scored.err;
  const nlohmann::json json = nlohmann::json::parse(read_text(dir / "out-report" / "report.json"));
  ASSERT_EQ(json["clips"].size(), 1U);
  EXPECT_TRUE(json["clips"][0]["modes"].contains("arbiter:fused"));
  EXPECT_TRUE(json["clips"][0]["modes"]["arbiter:fused"]["calibrated"].contains("test_good"));
}

TEST_F(CalibrateCommand, AnEntryForAnotherPluginVersionIsAWarningNotAnError) {
  ASSERT_EQ(calibrate({"--set", "train"}).exit_code, 0);
  std::string text = read_text(dir / "calibration.yaml");
  const std::string key = "version: \"";
  const size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at + key.size(), text.find('"', at + key.size()) - at - key.size(), "0.0.1");
  write_text(dir / "calibration.yaml", text);
  write_text(dir / "calibrated.yaml", ontology("calibrated", "calibration.yaml"));
  const monocle::test::HostRun check =
      run_host({"check", "--config", (dir / "calibrated.yaml").string(), "--plugin-path", plugins});
  EXPECT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.err.find("calibrated for version 0.0.1"), std::string::npos) << check.err;
}

TEST_F(CalibrateCommand, NoLabelledClipIsAnErrorThatSaysWhatToDo) {
  write_text(dir / "manifest.yaml", "clips:\n  - {name: gone, source: nowhere.avi, set: train}\n");
  const monocle::test::HostRun run = calibrate();
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("nothing to fit"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "calibration.yaml"));
}

TEST_F(CalibrateCommand, ASetNoClipIsInNamesTheSetsThereAre) {
  const monocle::test::HostRun run = calibrate({"--set", "trian"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("train, report"), std::string::npos) << run.err;
}

}  // namespace
