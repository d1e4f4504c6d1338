// floor_detection on the shared visp_cube_floor clip: the camera looks down
// (about 45 degrees) at a heavily textured poster with a dotted cube on it,
// in every frame. Prints the figures quoted in docs/agents-floor-detection.md:
//   build/bin/test_floor_detection_clips
#include "descriptor.hpp"
#include "floor_detection_agent.hpp"
#include "surface_scenes.hpp"
#include "test_frame.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

namespace {

using monocle::agents::floor_detection::floor_detection_descriptor;
using monocle::agents::floor_detection::FloorDetectionAgent;

// The cube's box drawn by hand on a few frames (looked at, not computed).
const std::map<int, cv::Rect> kCubeBoxes{{0, cv::Rect(182, 75, 68, 70)},
                                         {20, cv::Rect(178, 82, 68, 66)},
                                         {40, cv::Rect(145, 98, 83, 92)},
                                         {60, cv::Rect(115, 80, 107, 110)},
                                         {79, cv::Rect(100, 68, 122, 124)}};

// A region "lands on the cube" when its intersection over union with the
// hand-drawn box reaches this: loose, since the boxes are drawn by eye and
// the region is quantised to cells.
constexpr double kMinCubeIou = 0.3;

struct ClipFigures {
  int total = 0;
  int detected = 0;
  int labelled = 0;
  int labelled_hits = 0;
  float min_cheap_confidence = 1.0F;
};

ClipFigures run_visp_clip(const std::filesystem::path& frames) {
  ClipFigures figures;
  const monocle::test::DefaultParams params(floor_detection_descriptor());
  FloorDetectionAgent agent(monocle::sdk::Host(nullptr), params.params());
  int& total = figures.total;
  int& detected = figures.detected;
  int& labelled = figures.labelled;
  int& labelled_hits = figures.labelled_hits;
  double confidence_sum = 0.0;
  for (int index = 0;; ++index) {
    char name[16];
    std::snprintf(name, sizeof(name), "%04d.png", index);
    const std::filesystem::path file = frames / name;
    if (!std::filesystem::exists(file)) break;
    const cv::Mat image = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
    if (image.empty()) break;
    const monocle::test::TestFrame frame(image, static_cast<uint64_t>(index), index / 25.0, -45.0F);
    figures.min_cheap_confidence =
        std::min(figures.min_cheap_confidence, agent.evaluate_confidence(frame.frame()));
    monocle_result result{};
    result.struct_size = sizeof(result);
    monocle::sdk::Result writer(result);
    agent.process(frame.frame(), writer);
    ++total;
    detected += result.obstacle;
    confidence_sum += result.confidence;
    if (const auto box = kCubeBoxes.find(index); box != kCubeBoxes.end()) {
      ++labelled;
      const cv::Rect region(result.region.x, result.region.y, result.region.width,
                            result.region.height);
      const double iou = static_cast<double>((region & box->second).area()) /
                         static_cast<double>((region | box->second).area());
      const bool hit = result.has_region != 0 && iou >= kMinCubeIou;
      labelled_hits += hit ? 1 : 0;
      std::printf("frame %d: region %d,%d %dx%d, cube %d,%d %dx%d, IoU %.2f\n", index, region.x,
                  region.y, region.width, region.height, box->second.x, box->second.y,
                  box->second.width, box->second.height, result.has_region != 0 ? iou : 0.0);
    }
  }
  std::printf(
      "visp_cube_floor: %d frames, obstacle on %d (%.1f %%), mean confidence %.2f, "
      "region on the hand-labelled cube %d of %d\n",
      total, detected, 100.0 * detected / total, confidence_sum / total, labelled_hits, labelled);
  return figures;
}

std::filesystem::path visp_frames() {
  return std::filesystem::path(MONOCLE_SHARED_DATA_DIR) / "visp_cube_floor" / "frames";
}

// The pitch of -45 makes the agent active on every frame of the clip.
TEST(FloorDetectionClips, VispCubeFloorIsAFloorView) {
  if (!std::filesystem::exists(visp_frames())) GTEST_SKIP() << "visp_cube_floor not available";
  const ClipFigures figures = run_visp_clip(visp_frames());
  ASSERT_EQ(figures.total, 80);
  EXPECT_GT(figures.min_cheap_confidence, 0.4F);
}

// The target, not yet met (see docs/agents-floor-detection.md): with the
// defaults that keep every generated floor clean, the cube is found on 57 %
// of the frames, and on 3 of the 5 hand-labelled frames with IoU >= 0.3.
TEST(FloorDetectionClips, DISABLED_VispCubeFloorObstacleOnMostFrames) {
  if (!std::filesystem::exists(visp_frames())) GTEST_SKIP() << "visp_cube_floor not available";
  const ClipFigures figures = run_visp_clip(visp_frames());
  ASSERT_GT(figures.total, 0);
  EXPECT_GE(static_cast<double>(figures.detected) / figures.total, 0.8);
  EXPECT_EQ(figures.labelled_hits, figures.labelled);
}

}  // namespace
