// appearance_distance in the real host beside the real teachers, through
// the real binary on the bundled tour: the host's "distance" broadcasts
// reach it and teach it, and with --learned-state what it learnt is saved
// at the end and there at the start of the next run.
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using monocle::test::TempDir;
using nlohmann::json;

std::vector<json> run_sample(const TempDir& dir, const std::string& name,
                             const std::vector<std::string>& extra) {
  const std::string sample = std::string(MONOCLE_SOURCE_DIR) + "/tests/data/sample/";
  monocle::test::write_text(dir / "ontology.yaml",
                            "version: 1\nagents:\n  optical_flow: {}\n  appearance_variation: {}\n"
                            "  floor_detection: {}\n  appearance_distance: {}\n");
  std::vector<std::string> args{"run",
                                "--config",
                                (dir / "ontology.yaml").string(),
                                "--plugin-path",
                                MONOCLE_PLUGIN_DIR,
                                "--source",
                                sample + "video.avi",
                                "--imu",
                                sample + "imu.csv",
                                "--camera",
                                sample + "camera.yaml",
                                "--out",
                                (dir / (name + ".jsonl")).string(),
                                "--log-level",
                                "warn"};
  args.insert(args.end(), extra.begin(), extra.end());
  const monocle::test::HostRun run = monocle::test::run_host(args);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err.find("appearance_distance] learned state"), std::string::npos)
      << "no warning about the state: " << run.err;
  return monocle::test::read_json_lines(dir / (name + ".jsonl"));
}

double samples_at(const json& line) {
  return line["agents"]["appearance_distance"]["values"].value("samples", -1.0);
}

TEST(AppearanceDistanceHost, TaughtThroughTheMessageSpaceAndRemembersAcrossRuns) {
  const TempDir dir;
  const fs::path state = dir / "state";
  const std::vector<json> first = run_sample(
      dir, "first", {"--learned-state", state.string(), "--messages", (dir / "m.jsonl").string()});
  ASSERT_EQ(first.size(), 150U);
  EXPECT_EQ(first.front()["agents"]["appearance_distance"]["confidence"], 0.0);
  const double taught = samples_at(first.back());
  EXPECT_GE(taught, 30.0) << "the teachers' distances reached it";

  // The host broadcast the teachers' distances beside their confidences.
  int distances = 0;
  for (const json& message : monocle::test::read_json_lines(dir / "m.jsonl")) {
    if (message.value("concept", "") == "distance") {
      ++distances;
      EXPECT_NE(message.value("sender", ""), "host");
    }
  }
  EXPECT_GT(distances, 30);

  const fs::path file = state / "appearance_distance" / "appearance_distance.state";
  ASSERT_TRUE(fs::exists(file)) << "saved when the run ended";
  const std::vector<json> second = run_sample(dir, "second", {"--learned-state", state.string()});
  ASSERT_FALSE(second.empty());
  EXPECT_GE(samples_at(second.front()), taught) << "loaded before the first frame";
  EXPECT_GT(second.front()["agents"]["appearance_distance"]["confidence"].get<double>(), 0.0)
      << "a taught agent speaks from the first frame";

  // Without the option nothing is loaded: it starts untaught.
  const std::vector<json> fresh = run_sample(dir, "fresh", {});
  ASSERT_FALSE(fresh.empty());
  EXPECT_EQ(fresh.front()["agents"]["appearance_distance"]["confidence"], 0.0);
}

}  // namespace
