// The camera and danger sections of the ontology, and the camera sidecar of
// evaluation clips that uses the same keys.
#include "host_process.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/ontology/ontology_parse.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using monocle::InputError;
using monocle::parse_ontology;

constexpr const char* kAgents = "agents: {a: {}}\n";

std::string parse_errors(const std::string& text) {
  try {
    (void)parse_ontology(text, "onto.yaml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(OntologyCamera, AbsentMeansUnknownCameraAndDefaultDanger) {
  const monocle::Ontology ontology = parse_ontology(std::string("version: 1\n") + kAgents, "o");
  EXPECT_FALSE(ontology.camera.has_value());
  EXPECT_DOUBLE_EQ(ontology.danger.distance_m, 1.0);
  EXPECT_DOUBLE_EQ(ontology.danger.ttc_s, 2.0);
}

TEST(OntologyCamera, FieldOfViewForm) {
  const monocle::Ontology ontology = parse_ontology(
      std::string("version: 1\ncamera: {height_m: 0.3, hfov_deg: 62.2, pitch_deg: -10}\n"
                  "danger: {distance_m: 0.5}\n") +
          kAgents,
      "o");
  ASSERT_TRUE(ontology.camera.has_value());
  EXPECT_DOUBLE_EQ(ontology.camera->height_m, 0.3);
  EXPECT_DOUBLE_EQ(ontology.camera->hfov_deg.value_or(0.0), 62.2);
  EXPECT_FALSE(ontology.camera->fx.has_value());
  EXPECT_DOUBLE_EQ(ontology.camera->pitch_deg.value_or(0.0), -10.0);
  EXPECT_DOUBLE_EQ(ontology.camera->roll_deg, 0.0);
  EXPECT_DOUBLE_EQ(ontology.danger.distance_m, 0.5);
  EXPECT_DOUBLE_EQ(ontology.danger.ttc_s, 2.0) << "a key left out keeps its default";
}

TEST(OntologyCamera, IntrinsicsForm) {
  const monocle::Ontology ontology = parse_ontology(
      std::string("version: 1\ncamera:\n  height_m: 1.2\n  fx: 700\n  fy: 705\n  cx: 640\n"
                  "  cy: 360\n  k1: -0.1\n  k2: 0.02\n") +
          kAgents,
      "o");
  ASSERT_TRUE(ontology.camera.has_value());
  EXPECT_DOUBLE_EQ(ontology.camera->fx.value_or(0.0), 700.0);
  EXPECT_DOUBLE_EQ(ontology.camera->fy.value_or(0.0), 705.0);
  EXPECT_DOUBLE_EQ(ontology.camera->cx.value_or(0.0), 640.0);
  EXPECT_DOUBLE_EQ(ontology.camera->cy.value_or(0.0), 360.0);
  EXPECT_DOUBLE_EQ(ontology.camera->k1, -0.1);
  EXPECT_DOUBLE_EQ(ontology.camera->k2, 0.02);
  EXPECT_FALSE(ontology.camera->pitch_deg.has_value())
      << "no mounting pitch: orientation stays as given";
}

TEST(OntologyCamera, EveryProblemAtOnceWithItsPlace) {
  EXPECT_EQ(
      parse_errors(std::string("version: 1\ncamera:\n  height: 0.8\n  hfov_deg: 200\n") + kAgents),
      "onto.yaml:2:1: error: section 'camera' needs 'height_m', the optical centre's "
      "height above the floor in metres\n"
      "onto.yaml:3:3: error: unknown key 'height' in section 'camera'; valid keys: "
      "height_m, hfov_deg, fx, fy, cx, cy, image_width, image_height, k1, k2, pitch_deg, "
      "roll_deg\n"
      "onto.yaml:4:13: error: 'hfov_deg' in section 'camera' must be a number in "
      "1..179, got 200");
}

TEST(OntologyCamera, OneProjectionOnly) {
  EXPECT_NE(parse_errors(std::string("version: 1\ncamera: {height_m: 1, hfov_deg: 60, fx: 500}\n") +
                         kAgents)
                .find("gives both 'hfov_deg' and 'fx'; keep one"),
            std::string::npos);
  EXPECT_NE(parse_errors(std::string("version: 1\ncamera: {height_m: 1}\n") + kAgents)
                .find("needs 'hfov_deg' (horizontal field of view in degrees) or 'fx'"),
            std::string::npos);
  EXPECT_NE(parse_errors(std::string("version: 1\ncamera: {height_m: 1, hfov_deg: 60, cy: 3}\n") +
                         kAgents)
                .find("'cy' goes with 'fx', not with 'hfov_deg'"),
            std::string::npos);
  EXPECT_NE(parse_errors(std::string("version: 1\ncamera: {height_m: 1, fx: 500, roll_deg: 3}\n") +
                         kAgents)
                .find("'roll_deg' needs 'pitch_deg'"),
            std::string::npos);
}

TEST(OntologyCamera, DangerIsChecked) {
  EXPECT_EQ(parse_errors(std::string("version: 1\ndanger: {distance_m: 0, ttc: 2}\n") + kAgents),
            "onto.yaml:2:22: error: 'distance_m' in section 'danger' must be a number in "
            "0.01..1000, got 0\n"
            "onto.yaml:2:25: error: unknown key 'ttc' in section 'danger'; valid keys: "
            "distance_m, ttc_s");
  EXPECT_NE(parse_errors(std::string("version: 1\ndanger: {ttc_s: .inf}\n") + kAgents)
                .find("'ttc_s' in section 'danger' must be a number"),
            std::string::npos);
}

TEST(CameraFile, SidecarReadsBothSections) {
  const monocle::test::TempDir dir;
  monocle::test::write_text(dir / "camera.yaml",
                            "# a clip's camera\ncamera:\n  height_m: 0.8\n  hfov_deg: 60\n"
                            "  pitch_deg: 0\n  roll_deg: 0\ndanger:\n  distance_m: 1.5\n");
  const monocle::CameraFile file = monocle::load_camera_file(dir / "camera.yaml");
  ASSERT_TRUE(file.camera.has_value());
  EXPECT_DOUBLE_EQ(file.camera->height_m, 0.8);
  ASSERT_TRUE(file.danger.has_value());
  EXPECT_DOUBLE_EQ(file.danger->distance_m, 1.5);
  // A sidecar without ttc_s: its labels have no TTC rule.
  EXPECT_DOUBLE_EQ(file.danger->ttc_s, 0.0);
}

TEST(CameraFile, ProblemsNameTheFileAndLine) {
  const monocle::test::TempDir dir;
  monocle::test::write_text(dir / "camera.yaml",
                            "camera:\n  height_m: -1\n  fx: 500\nagents: {}\n");
  try {
    (void)monocle::load_camera_file(dir / "camera.yaml");
    FAIL() << "accepted";
  } catch (const InputError& error) {
    const std::string file = (dir / "camera.yaml").string();
    EXPECT_EQ(std::string(error.what()),
              file +
                  ":2:13: error: 'height_m' in section 'camera' must be a number in "
                  "0.01..50, got -1\n" +
                  file +
                  ":4:1: error: unknown key 'agents' at the top level; valid keys: camera, "
                  "danger");
  }
  EXPECT_THROW((void)monocle::load_camera_file(dir / "missing.yaml"), InputError);
}

}  // namespace
