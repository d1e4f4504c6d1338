// A decision's TTC and distance brought from when they were measured to the
// frame decided (decide/measure_age.hpp): the arithmetic, and on a real run
// (the real binary, the shipped agents and ontology, the bundled sample)
// every decision's TTC is one of its agents' TTCs counted down by that
// result's age.
#include "host_process.hpp"

#include <monocle/decide/measure_age.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace {

using monocle::bring_measures_to;
using monocle::closing_speed_of;
using monocle::Decision;

Decision measured_at(double t_s, std::optional<double> ttc_s, std::optional<double> distance_m,
                     std::optional<double> closing_mps = std::nullopt) {
  Decision decision;
  decision.ttc_s = ttc_s;
  decision.ttc_measured_t = t_s;
  decision.distance_m = distance_m;
  decision.distance_measured_t = t_s;
  decision.distance_closing_mps = closing_mps;
  return decision;
}

TEST(MeasureAge, AFreshMeasureStaysAsMeasured) {
  Decision decision = measured_at(2.0, 5.0, 3.0, 0.6);
  bring_measures_to(decision, 2.0, 1.0);
  EXPECT_DOUBLE_EQ(*decision.ttc_s, 5.0);
  EXPECT_DOUBLE_EQ(*decision.distance_m, 3.0);
}

TEST(MeasureAge, ACarriedTtcCountsDownOneSecondASecondToContact) {
  Decision decision = measured_at(2.0, 5.0, std::nullopt);
  bring_measures_to(decision, 2.3, std::nullopt);
  EXPECT_NEAR(*decision.ttc_s, 4.7, 1e-12);
  Decision late = measured_at(2.0, 0.2, std::nullopt);
  bring_measures_to(late, 2.3, std::nullopt);
  EXPECT_DOUBLE_EQ(*late.ttc_s, 0.0);
}

TEST(MeasureAge, ARecedingTtcStays) {
  Decision decision = measured_at(2.0, -4.0, std::nullopt);
  bring_measures_to(decision, 2.3, std::nullopt);
  EXPECT_DOUBLE_EQ(*decision.ttc_s, -4.0);
}

TEST(MeasureAge, ACarriedDistanceShrinksByTheKnownSpeedFirst) {
  Decision decision = measured_at(2.0, std::nullopt, 3.0, 0.6);
  bring_measures_to(decision, 2.5, 1.0);  // odometry says 1 m/s: it wins over 0.6
  EXPECT_NEAR(*decision.distance_m, 2.5, 1e-12);
  Decision stopped = measured_at(2.0, std::nullopt, 3.0, 0.6);
  bring_measures_to(stopped, 2.5, 0.0);  // known to stand still
  EXPECT_DOUBLE_EQ(*stopped.distance_m, 3.0);
  Decision reversing = measured_at(2.0, std::nullopt, 3.0, 0.6);
  bring_measures_to(reversing, 2.5, -0.5);
  EXPECT_DOUBLE_EQ(*reversing.distance_m, 3.0);
}

TEST(MeasureAge, WithoutASpeedTheResultsOwnClosingSpeedShrinksIt) {
  Decision decision = measured_at(2.0, std::nullopt, 3.0, 0.6);
  bring_measures_to(decision, 2.5, std::nullopt);
  EXPECT_NEAR(*decision.distance_m, 2.7, 1e-12);
  Decision unknown = measured_at(2.0, std::nullopt, 3.0);
  bring_measures_to(unknown, 2.5, std::nullopt);
  EXPECT_DOUBLE_EQ(*unknown.distance_m, 3.0);
  Decision reached = measured_at(2.0, std::nullopt, 0.1, 0.6);
  bring_measures_to(reached, 2.5, std::nullopt);
  EXPECT_DOUBLE_EQ(*reached.distance_m, 0.0);
}

TEST(MeasureAge, TheClosingSpeedIsDistanceOverAFinitePositiveTtc) {
  monocle_result result{};
  result.has_distance = 1;
  result.distance_m = 3.0F;
  result.has_ttc = 1;
  result.ttc_s = 5.0F;
  ASSERT_TRUE(closing_speed_of(result).has_value());
  EXPECT_NEAR(*closing_speed_of(result), 0.6, 1e-6);
  for (const float ttc : {0.0F, -2.0F, std::numeric_limits<float>::infinity()}) {
    result.ttc_s = ttc;
    EXPECT_FALSE(closing_speed_of(result).has_value()) << ttc;
  }
  result.ttc_s = 5.0F;
  result.has_distance = 0;
  EXPECT_FALSE(closing_speed_of(result).has_value());
}

// Every decision's TTC, from the line alone: some agent's TTC counted down by
// its result's age (frames x the frame time), and at least one decision
// rests on a TTC counted down, or the test would not test the rule.
TEST(MeasureAge, OnARealRunEveryDecisionsTtcIsAnAgentsCountedDownByItsAge) {
  const monocle::test::TempDir dir;
  const std::filesystem::path sample =
      std::filesystem::path(MONOCLE_SOURCE_DIR) / "tests/data/sample";
  const std::filesystem::path out = dir / "decisions.jsonl";
  const auto run = monocle::test::run_host(
      {"run", "--config", std::string(MONOCLE_SOURCE_DIR) + "/config/ontology.yaml", "--source",
       (sample / "video.avi").string(), "--imu", (sample / "imu.csv").string(), "--camera",
       (sample / "camera.yaml").string(), "--schedule", "adaptive", "--out", out.string(),
       "--log-level", "error"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<nlohmann::json> lines = monocle::test::read_json_lines(out);
  ASSERT_GT(lines.size(), 100U);
  const double frame_s = lines[1].at("t").get<double>() - lines[0].at("t").get<double>();
  int counted_down = 0;
  for (const nlohmann::json& line : lines) {
    if (!line.at("ttc_s").is_number()) continue;
    const auto ttc = line.at("ttc_s").get<double>();
    bool explained = false;
    bool by_a_carried_result = false;
    for (const auto& [id, agent] : line.at("agents").items()) {
      if (!agent.contains("ttc_s") || !agent.at("ttc_s").is_number()) continue;
      const auto own = agent.at("ttc_s").get<double>();
      const double age_s = agent.at("age").get<double>() * frame_s;
      const double expected = own < 0.0 ? own : std::max(0.0, own - age_s);
      // The lines print the agents' float TTCs.
      if (std::fabs(ttc - expected) <= 1e-4 * std::max(1.0, std::fabs(expected))) {
        explained = true;
        by_a_carried_result = by_a_carried_result || (age_s > 0.0 && own > 0.0);
      }
    }
    EXPECT_TRUE(explained) << "frame " << line.at("frame") << ": ttc " << ttc
                           << " is no agent's TTC counted down by its age";
    if (by_a_carried_result) ++counted_down;
  }
  EXPECT_GT(counted_down, 0) << "no decision took a carried TTC: the rule was not exercised";
}

}  // namespace
