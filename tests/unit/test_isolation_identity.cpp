// Process isolation changes where the agents run, not what they answer: the
// bundled sample's decisions with the shipped ontology are the same JSONL in
// process and with every agent in a child process (host.isolation: process),
// under both schedules, once the timing field (cpu_ms) is removed, as
// tools/decision-snapshot.sh compares them.
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace {

using monocle::test::read_json_lines;
using monocle::test::read_text;
using monocle::test::run_host;
using monocle::test::TempDir;
using monocle::test::write_text;

const std::filesystem::path kSource = MONOCLE_SOURCE_DIR;
const std::filesystem::path kSample = kSource / "tests" / "data" / "sample";

// The shipped ontology with one more host key; its calibration file named
// absolutely, since the copy lives elsewhere.
std::string isolated_copy_of_the_shipped_ontology() {
  std::string text = read_text(kSource / "config" / "ontology.yaml");
  const auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "config/ontology.yaml has no '" << from << "'";
    if (at != std::string::npos) text.replace(at, from.size(), to);
  };
  replace("\nhost:\n", "\nhost:\n  isolation: process\n");
  replace("calibration: calibration.yaml",
          "calibration: " + (kSource / "config" / "calibration.yaml").string());
  return text;
}

void drop_timing(nlohmann::json& value) {
  if (value.is_object()) {
    value.erase("cpu_ms");
    for (auto& member : value) drop_timing(member);
  } else if (value.is_array()) {
    for (auto& member : value) drop_timing(member);
  }
}

std::vector<nlohmann::json> decisions(const std::filesystem::path& config,
                                      const std::string& schedule, const TempDir& dir,
                                      const std::string& name) {
  const auto run =
      run_host({"run", "--config", config.string(), "--source", (kSample / "video.avi").string(),
                "--imu", (kSample / "imu.csv").string(), "--camera",
                (kSample / "camera.yaml").string(), "--schedule", schedule, "--out",
                (dir / name).string(), "--summary", (dir / (name + ".summary")).string()});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  std::vector<nlohmann::json> lines = read_json_lines(dir / name);
  for (auto& line : lines) drop_timing(line);
  return lines;
}

class IsolationIdentity : public ::testing::TestWithParam<std::string> {};

TEST_P(IsolationIdentity, TheSamplesDecisionsAreTheSameInAndOutOfProcess) {
  const TempDir dir;
  write_text(dir / "isolated.yaml", isolated_copy_of_the_shipped_ontology());
  const auto in_process = decisions(kSource / "config" / "ontology.yaml", GetParam(), dir, "in");
  const auto isolated = decisions(dir / "isolated.yaml", GetParam(), dir, "out");
  ASSERT_EQ(in_process.size(), 150U);
  ASSERT_EQ(isolated.size(), in_process.size());
  for (size_t i = 0; i < in_process.size(); ++i) {
    ASSERT_EQ(isolated[i], in_process[i]) << "frame " << i << " differs";
  }
  // And the isolated run did run out of process.
  const auto summary = nlohmann::json::parse(read_text(dir / "out.summary"));
  for (const auto& agent : summary.at("agents")) {
    EXPECT_EQ(agent.at("isolation"), "process") << agent.at("id");
    EXPECT_EQ(agent.at("restarts"), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(BothSchedules, IsolationIdentity,
                         ::testing::Values("adaptive", "all-threads"), [](const auto& test_param) {
                           return test_param.param == "adaptive" ? std::string("adaptive")
                                                                 : std::string("all_threads");
                         });

}  // namespace
