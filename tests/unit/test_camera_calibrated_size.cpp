// Intrinsics calibrated at one size, frames at another: the camera section's
// image_width / image_height scale fx, fy, cx, cy to the frames (through the
// real host to a real plugin), and the host warns where the intrinsics and
// the frames cannot both be right.
#include "host_process.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/ontology/ontology_parse.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using monocle::test::HostRun;
using monocle::test::TempDir;
using nlohmann::json;

// The bundled sample is 320x240.
HostRun run_probe(const TempDir& dir, const std::string& camera) {
  monocle::test::write_text(dir / "ontology.yaml",
                            "version: 1\ncamera: " + camera + "\nagents:\n  geometry_probe: {}\n");
  return monocle::test::run_host(
      {"run", "--config", (dir / "ontology.yaml").string(), "--plugin-path",
       std::string(MONOCLE_TEST_PLUGIN_DIR) + "/geometry", "--source",
       std::string(MONOCLE_SOURCE_DIR) + "/tests/data/sample/video.avi", "--max-frames", "2",
       "--out", (dir / "decisions.jsonl").string(), "--log-level", "warn", "--quiet"});
}

json probe_values(const TempDir& dir) {
  const std::vector<json> lines = monocle::test::read_json_lines(dir / "decisions.jsonl");
  return lines.empty() ? json::object() : lines.front()["agents"]["geometry_probe"]["values"];
}

std::string parse_errors(const std::string& camera) {
  try {
    (void)monocle::parse_ontology("version: 1\ncamera: " + camera + "\nagents: {a: {}}\n",
                                  "onto.yaml");
  } catch (const monocle::InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(CameraCalibratedSize, IntrinsicsScaleToTheFramesSize) {
  const TempDir dir;
  const HostRun run = run_probe(dir,
                                "{height_m: 1.2, fx: 600, fy: 610, cx: 330, cy: 250, "
                                "image_width: 640, image_height: 480}");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json values = probe_values(dir);
  EXPECT_DOUBLE_EQ(values["fx"].get<double>(), 300.0);
  EXPECT_DOUBLE_EQ(values["fy"].get<double>(), 305.0);
  EXPECT_DOUBLE_EQ(values["cx"].get<double>(), 165.0);
  EXPECT_DOUBLE_EQ(values["cy"].get<double>(), 125.0);
  EXPECT_EQ(run.err.find("warn"), std::string::npos) << "same aspect ratio: nothing to say\n"
                                                     << run.err;
}

TEST(CameraCalibratedSize, AtTheirOwnSizeTheyAreAsGiven) {
  const TempDir dir;
  const HostRun run =
      run_probe(dir, "{height_m: 1.2, fx: 300, cy: 100, image_width: 320, image_height: 240}");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json values = probe_values(dir);
  EXPECT_DOUBLE_EQ(values["fx"].get<double>(), 300.0);
  EXPECT_DOUBLE_EQ(values["fy"].get<double>(), 300.0) << "fy defaults to fx";
  EXPECT_DOUBLE_EQ(values["cx"].get<double>(), 160.0) << "cx defaults to the frames' centre";
  EXPECT_DOUBLE_EQ(values["cy"].get<double>(), 100.0);
}

TEST(CameraCalibratedSize, AnotherAspectRatioIsScaledPerAxisAndWarned) {
  const TempDir dir;
  const HostRun run = run_probe(
      dir, "{height_m: 1.2, fx: 1000, cx: 640, cy: 360, image_width: 1280, image_height: 720}");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json values = probe_values(dir);
  EXPECT_DOUBLE_EQ(values["fx"].get<double>(), 250.0);
  EXPECT_DOUBLE_EQ(values["fy"].get<double>(), 1000.0 / 3.0);
  EXPECT_DOUBLE_EQ(values["cx"].get<double>(), 160.0);
  EXPECT_DOUBLE_EQ(values["cy"].get<double>(), 120.0);
  EXPECT_NE(run.err.find("calibrated at 1280x720 and the frames are 320x240, another aspect "
                         "ratio"),
            std::string::npos)
      << run.err;
}

TEST(CameraCalibratedSize, APrincipalPointOutsideTheFramesIsWarned) {
  const TempDir dir;
  const HostRun run = run_probe(dir, "{height_m: 1.2, fx: 1000, cx: 640, cy: 360}");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_DOUBLE_EQ(probe_values(dir)["cx"].get<double>(), 640.0) << "used as given";
  EXPECT_NE(run.err.find("principal point (640, 360) lies outside the 320x240 frames"),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("'image_width' and 'image_height'"), std::string::npos) << run.err;
}

TEST(CameraCalibratedSize, TheSizeGoesWithFxWhole) {
  EXPECT_NE(parse_errors("{height_m: 1, fx: 500, image_width: 640}")
                .find("'image_width' and 'image_height' go together"),
            std::string::npos);
  EXPECT_NE(parse_errors("{height_m: 1, hfov_deg: 60, image_width: 640, image_height: 480}")
                .find("'image_width' goes with 'fx', not with 'hfov_deg'"),
            std::string::npos);
  EXPECT_NE(parse_errors("{height_m: 1, fx: 500, image_width: 640.5, image_height: 480}")
                .find("onto.yaml:2:45: error: 'image_width' in section 'camera' must be an integer "
                      "in 1..65536, got 640.5"),
            std::string::npos)
      << parse_errors("{height_m: 1, fx: 500, image_width: 640.5, image_height: 480}");
  EXPECT_EQ(parse_errors("{height_m: 1, fx: 500, image_width: 640, image_height: 480}"),
            "no error");
}

}  // namespace
