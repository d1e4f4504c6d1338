// The freshness rule, checked on every frame of real runs (the real binary,
// the shipped agents and ontology, the bundled sample and rendered clips): a
// decision rests on a result carried from an earlier frame only when the
// urgency rule let it stand, and the line says so. Carrying a calm answer is
// what makes the adaptive schedule cheap, so the test also checks that it
// happens.
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <regex>
#include <string>

namespace {

using monocle::test::read_json_lines;
using monocle::test::run_host;
using monocle::test::TempDir;

constexpr double kMargin = 2.0;   // UrgencyRule::margin
constexpr int kMaxPeriod = 10;    // config/ontology.yaml: period max of every agent
constexpr double kMaxAgeS = 0.3;  // UrgencyRule::max_age_s

struct Clip {
  std::string name;
  std::filesystem::path video;
  std::filesystem::path imu;
  std::filesystem::path camera;
};

struct Danger {
  double distance_m = 1.0;
  double ttc_s = 0.0;  // no TTC rule unless the file gives one
};

// The danger section of a clip's camera file (the rule its run uses; every
// clip here has one).
Danger danger_of(const std::filesystem::path& camera_file) {
  std::ifstream in(camera_file);
  Danger danger;
  bool in_danger = false;
  const std::regex entry(R"(^\s+(distance_m|ttc_s):\s*([0-9.]+))");
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != ' ' && line[0] != '#')
      in_danger = line.rfind("danger:", 0) == 0;
    std::smatch match;
    if (in_danger && std::regex_search(line, match, entry)) {
      (match[1] == "distance_m" ? danger.distance_m : danger.ttc_s) = std::stod(match[2]);
    }
  }
  return danger;
}

struct Tally {
  int fresh = 0;
  int calm = 0;
  int calm_pivots = 0;  // carried results a fused decision turned on, not named
};

// What "calm" promises of a carried clear result `report` that is `age`
// frames old, from the line alone.
void expect_calm(const nlohmann::json& report, int age, const Danger& danger, double frame_s,
                 const std::string& where) {
  EXPECT_EQ(report.at("age"), age) << where;
  EXPECT_LT(age, kMaxPeriod) << where;
  EXPECT_LE(age * frame_s, kMaxAgeS + 1e-6) << where;
  EXPECT_EQ(report.at("obstacle"), false) << where;
  const bool has_ttc = report.contains("ttc_s") && report.at("ttc_s").is_number();
  const bool has_distance = report.contains("distance_m") && report.at("distance_m").is_number();
  if (has_ttc && danger.ttc_s > 0.0) {
    const auto ttc = report.at("ttc_s").get<double>();
    EXPECT_TRUE(ttc < 0.0 || ttc >= kMargin * danger.ttc_s) << where << ": ttc " << ttc;
  }
  if (has_distance) {
    EXPECT_GE(report.at("distance_m").get<double>(), kMargin * danger.distance_m) << where;
  }
}

// The agents a fused decision turned on: each pulls towards the decided
// answer, and without its pull the answer would flip (held by hysteresis,
// every agent in favour).
std::vector<std::string> pivots_of(const nlohmann::json& line) {
  const nlohmann::json& why = line.at("why");
  if (!why.contains("contributions") || !why.contains("obstacle_probability")) return {};
  const bool obstacle = line.at("obstacle").get<bool>();
  const double p = std::clamp(why.at("obstacle_probability").get<double>(), 1e-12, 1.0 - 1e-12);
  const double log_odds = std::log(p / (1.0 - p));
  std::vector<std::string> pivots;
  for (const auto& [agent, pull] : why.at("contributions").items()) {
    const auto pull_value = pull.get<double>();
    if ((pull_value > 0.0) == obstacle && (log_odds - pull_value > 0.0) != obstacle) {
      pivots.push_back(agent);
    }
  }
  return pivots;
}

// Every line of one run: the rule holds, and what was carried is counted.
void check_run(const Clip& clip, const std::filesystem::path& out, Tally& tally) {
  const Danger danger = danger_of(clip.camera);
  const std::vector<nlohmann::json> lines = read_json_lines(out);
  ASSERT_GT(lines.size(), 50U) << clip.name;
  // Every clip here has a constant frame rate.
  const double frame_s = lines[1].at("t").get<double>() - lines[0].at("t").get<double>();
  for (const nlohmann::json& line : lines) {
    const std::string where = clip.name + " frame " + line.at("frame").dump();
    if (line.at("agent").is_null()) continue;  // unknown: nothing was taken
    const auto named = line.at("agent").get<std::string>();
    for (const std::string& pivot : pivots_of(line)) {
      if (pivot == named) continue;
      const nlohmann::json& report = line.at("agents").at(pivot);
      const auto pivot_age = report.at("age").get<int>();
      if (pivot_age == 0) continue;
      std::string pivot_where = where;
      pivot_where.append(", ").append(pivot).append(" (a pivot)");
      expect_calm(report, pivot_age, danger, frame_s, pivot_where);
      ++tally.calm_pivots;
    }
    const nlohmann::json& why = line.at("why");
    const auto age = line.at("age").get<int>();
    if (age == 0) {
      EXPECT_FALSE(why.contains("carried")) << where;
      ++tally.fresh;
      continue;
    }
    ASSERT_TRUE(why.contains("carried")) << where << ": a carried result decided, unexplained";
    EXPECT_EQ(why.at("carried"), "calm") << where << ": a replay recomputes what is not calm";
    ++tally.calm;
    expect_calm(line.at("agents").at(named), age, danger, frame_s, where);
    EXPECT_EQ(line.at("obstacle"), false) << where;
  }
}

std::vector<Clip> clips(const TempDir& dir) {
  const std::filesystem::path sample =
      std::filesystem::path(MONOCLE_SOURCE_DIR) / "tests/data/sample";
  std::vector<Clip> all{
      {"sample", sample / "video.avi", sample / "imu.csv", sample / "camera.yaml"}};
  const std::string scenegen = std::string(MONOCLE_BINARY_DIR) + "/bin/scenegen";
  for (const char* scenario : {"mixed_tour", "far_wall_approach_near", "free_corridor",
                               "obstacle_approach_stop", "floor_object_level"}) {
    const std::string command = scenegen + " --out " + (dir / "scenarios").string() +
                                " --seed 9 --only " + scenario + " >/dev/null 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0)
        << command;  // NOLINT(cert-env33-c): the test's own tool
    const std::filesystem::path folder = dir / "scenarios" / (std::string(scenario) + "-s9");
    all.push_back({std::string(scenario) + "-s9", folder / "video.avi", folder / "imu.csv",
                   folder / "camera.yaml"});
  }
  return all;
}

TEST(DecisionFreshness, ACarriedResultDecidesOnlyWhenTheUrgencyRuleLetsItStand) {
  const TempDir dir;
  Tally tally;
  for (const Clip& clip : clips(dir)) {
    const std::filesystem::path out = dir / (clip.name + ".jsonl");
    const auto run = run_host(
        {"run", "--config", std::string(MONOCLE_SOURCE_DIR) + "/config/ontology.yaml", "--source",
         clip.video.string(), "--imu", clip.imu.string(), "--camera", clip.camera.string(),
         "--schedule", "adaptive", "--out", out.string(), "--log-level", "error"});
    ASSERT_EQ(run.exit_code, 0) << clip.name << ": " << run.err;
    check_run(clip, out, tally);
  }
  std::cout << "decisions on a fresh result " << tally.fresh << ", on a calm carried one "
            << tally.calm << "; carried calm results a fused decision turned on "
            << tally.calm_pivots << "\n";
  // The rule is exercised both ways: calm answers stand, the rest is fresh.
  EXPECT_GT(tally.calm, 20) << "no calm answer was carried: the urgency rule never applied";
  EXPECT_GT(tally.fresh, 100);
}

}  // namespace
