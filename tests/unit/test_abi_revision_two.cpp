// ABI revision 2 through the real host and a real plugin: the ontology's
// camera (intrinsics for the frame's size) and danger rule and the platform's
// speed reach the agent with every frame, and the typed distance, focus of
// expansion and free-space boundary it reports reach the decision lines.
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using monocle::test::TempDir;
using nlohmann::json;

json first_probe(const TempDir& dir, const std::string& sections,
                 const std::vector<std::string>& extra) {
  const std::vector<json> lines = monocle::test::run_sample(
      dir.path(), "version: 1\n" + sections + "agents:\n  geometry_probe: {}\n",
      std::string(MONOCLE_TEST_PLUGIN_DIR) + "/geometry", 3, extra);
  EXPECT_EQ(lines.size(), 3U);
  return lines.empty() ? json::object() : lines.front();
}

TEST(AbiRevisionTwo, CameraDangerAndSpeedReachTheAgent) {
  const TempDir dir;
  const json line = first_probe(dir,
                                "camera: {height_m: 0.8, hfov_deg: 60, pitch_deg: -10}\n"
                                "danger: {distance_m: 1.5, ttc_s: 3}\n",
                                {"--speed", "0.7"});
  const json& values = line["agents"]["geometry_probe"]["values"];
  EXPECT_EQ(values["has_camera"], 1.0);
  EXPECT_DOUBLE_EQ(values["height_m"].get<double>(), 0.8);
  // The bundled sample is 320x240: fx = 160 / tan(30 deg).
  EXPECT_NEAR(values["fx"].get<double>(), 160.0 / std::tan(M_PI / 6.0), 1e-9);
  EXPECT_DOUBLE_EQ(values["fy"].get<double>(), values["fx"].get<double>());
  EXPECT_DOUBLE_EQ(values["cx"].get<double>(), 160.0);
  EXPECT_DOUBLE_EQ(values["cy"].get<double>(), 120.0);
  EXPECT_DOUBLE_EQ(values["danger_distance_m"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(values["danger_ttc_s"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(values["speed_mps"].get<double>(), 0.7);
  // No --imu, no --pitch: the mounting pitch of the camera section applies.
  EXPECT_EQ(values["pitch_known"], 1.0);
  EXPECT_NEAR(values["pitch_deg"].get<double>(), -10.0, 1e-6);
}

// `monocle run --camera FILE`: the file's sections replace the ontology's,
// a danger section without ttc_s meaning "no TTC rule" as in a clip sidecar.
TEST(AbiRevisionTwo, CameraFileReplacesTheOntologysSections) {
  const TempDir dir;
  monocle::test::write_text(dir / "camera.yaml",
                            "camera: {height_m: 0.45, hfov_deg: 90}\ndanger: {distance_m: 2.5}\n");
  const json line = first_probe(dir,
                                "camera: {height_m: 0.8, hfov_deg: 60}\n"
                                "danger: {distance_m: 1.5, ttc_s: 3}\n",
                                {"--camera", (dir / "camera.yaml").string()});
  const json& values = line["agents"]["geometry_probe"]["values"];
  EXPECT_DOUBLE_EQ(values["height_m"].get<double>(), 0.45);
  EXPECT_NEAR(values["fx"].get<double>(), 160.0, 1e-9);  // 160 / tan(45 deg)
  EXPECT_DOUBLE_EQ(values["danger_distance_m"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(values["danger_ttc_s"].get<double>(), 0.0);
}

TEST(AbiRevisionTwo, IntrinsicsAndDefaultsWhenTheOntologySaysLess) {
  const TempDir dir;
  const json with_fx = first_probe(dir, "camera: {height_m: 1.2, fx: 300, cy: 100}\n", {});
  const json& values = with_fx["agents"]["geometry_probe"]["values"];
  EXPECT_DOUBLE_EQ(values["fx"].get<double>(), 300.0);
  EXPECT_DOUBLE_EQ(values["fy"].get<double>(), 300.0);
  EXPECT_DOUBLE_EQ(values["cx"].get<double>(), 160.0);
  EXPECT_DOUBLE_EQ(values["cy"].get<double>(), 100.0);
  EXPECT_EQ(values["pitch_known"], 0.0) << "no mounting pitch given: orientation stays unknown";
  EXPECT_DOUBLE_EQ(values["danger_distance_m"].get<double>(), 1.0) << "the default danger";
  EXPECT_DOUBLE_EQ(values["danger_ttc_s"].get<double>(), 2.0);
  EXPECT_LT(values["speed_mps"].get<double>(), 0.0) << "no speed given: unknown";

  const json without = first_probe(dir, "", {"--pitch", "-30"});
  EXPECT_EQ(without["agents"]["geometry_probe"]["values"]["has_camera"], 0.0);
  EXPECT_NEAR(without["agents"]["geometry_probe"]["values"]["pitch_deg"].get<double>(), -30.0,
              1e-6);
}

TEST(AbiRevisionTwo, TypedAnswersReachTheDecisionLine) {
  const TempDir dir;
  const json line = first_probe(dir, "", {});
  const json& agent = line["agents"]["geometry_probe"];
  EXPECT_DOUBLE_EQ(agent["distance_m"].get<double>(), 2.5);
  EXPECT_EQ(agent["foe"], json::array({10.0, 20.0}));
  EXPECT_EQ(agent["free_space_m"], json::array({1.0, 2.0, nullptr, 3.0}))
      << "an infinite free distance is written null";
  EXPECT_DOUBLE_EQ(line["distance_m"].get<double>(), 2.5) << "the chosen agent's distance";
}

}  // namespace
