// appearance_variation on the shared cup_plain_wall clip: a static camera at
// a plain white wall with a black cup moved about in front of it. The wall
// is a close obstacle in every frame, but the clip states no camera. Prints
// the figures quoted in docs/agents-appearance-variation.md:
//   build/bin/test_appearance_variation_clips --gtest_also_run_disabled_tests
#include "appearance_variation_agent.hpp"
#include "descriptor.hpp"
#include "surface_scenes.hpp"
#include "test_frame.hpp"

#include <gtest/gtest.h>

#include "result_values.hpp"

#include <opencv2/videoio.hpp>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using monocle::agents::appearance_variation::appearance_variation_descriptor;
using monocle::agents::appearance_variation::AppearanceVariationAgent;

struct FrameFigures {
  double central_bits = 0.0;
  double whole_bits = 0.0;
  double plain_share = 0.0;
  bool obstacle = false;
  float confidence = 0.0F;
  float cheap_confidence = 0.0F;
};

double value_of(const monocle_result& result, const std::string& name) {
  return monocle::test::find_value(result, name).value_or(0.0);
}

std::vector<FrameFigures> run_cup_clip() {
  const std::filesystem::path clip =
      std::filesystem::path(MONOCLE_SHARED_DATA_DIR) / "cup_plain_wall" / "cup.mp4";
  std::vector<FrameFigures> figures;
  if (!std::filesystem::exists(clip)) return figures;
  cv::VideoCapture capture(clip.string());
  if (!capture.isOpened()) return figures;
  const monocle::test::DefaultParams params(appearance_variation_descriptor());
  AppearanceVariationAgent agent(monocle::sdk::Host(nullptr), params.params());
  cv::Mat image;
  for (uint64_t index = 0; capture.read(image); ++index) {
    // Static camera facing the wall: level (pitch 0) as the host would know.
    const monocle::test::TestFrame frame(image, index, static_cast<double>(index) / 30.0, 0.0F);
    FrameFigures row;
    row.cheap_confidence = agent.evaluate_confidence(frame.frame());
    monocle_result result{};
    result.struct_size = sizeof(result);
    monocle::sdk::Result writer(result);
    agent.process(frame.frame(), writer);
    row.obstacle = result.obstacle != 0;
    row.confidence = result.confidence;
    row.central_bits = value_of(result, "entropy_central_bits");
    row.whole_bits = value_of(result, "entropy_whole_bits");
    row.plain_share = value_of(result, "plain_central_share");
    figures.push_back(row);
  }
  return figures;
}

// The clip has no camera sidecar: no distance can be known, so the answer is
// the plain-view proxy at low confidence on every frame.
TEST(AppearanceVariationClips, CupPlainWallIsTheProxyObstacleWithoutACamera) {
  const std::vector<FrameFigures> figures = run_cup_clip();
  if (figures.empty()) GTEST_SKIP() << "cup_plain_wall clip not available";
  size_t obstacle_frames = 0;
  size_t confident_obstacle_frames = 0;
  float most_confident = 0.0F;
  double central_min = 99.0;
  double central_max = 0.0;
  double central_sum = 0.0;
  for (const FrameFigures& row : figures) {
    obstacle_frames += row.obstacle ? 1 : 0;
    confident_obstacle_frames += (row.obstacle && row.confidence >= 0.7F) ? 1 : 0;
    most_confident = std::max(most_confident, row.confidence);
    central_min = std::min(central_min, row.central_bits);
    central_max = std::max(central_max, row.central_bits);
    central_sum += row.central_bits;
  }
  const auto frames = static_cast<double>(figures.size());
  std::printf(
      "cup_plain_wall: %zu frames, obstacle %.1f %%, obstacle with confidence >= 0.7 "
      "%.1f %%, central entropy min %.2f mean %.2f max %.2f bits\n",
      figures.size(), 100.0 * static_cast<double>(obstacle_frames) / frames,
      100.0 * static_cast<double>(confident_obstacle_frames) / frames, central_min,
      central_sum / frames, central_max);
  // The cup and the hand cover up to half of the central region, and the
  // wall cells beside them (shadow, the table's edge) are not all plain, so
  // one plain surface covers 40-45 % of the centre on most frames, just
  // below plain_share (figures in the docs); the bound guards the measured
  // rate.
  EXPECT_GE(static_cast<double>(obstacle_frames) / frames, 0.18);
  EXPECT_EQ(confident_obstacle_frames, 0U);
  EXPECT_LE(most_confident, 0.3F);
}

// Per-frame table, for tuning (disabled: prints only).
TEST(AppearanceVariationClips, DISABLED_PrintCupPerFrame) {
  const std::vector<FrameFigures> figures = run_cup_clip();
  if (figures.empty()) GTEST_SKIP() << "cup_plain_wall clip not available";
  for (size_t i = 0; i < figures.size(); ++i) {
    std::printf(
        "%zu central %.2f whole %.2f plain share %.2f obstacle %d confidence %.2f cheap %.2f\n", i,
        figures[i].central_bits, figures[i].whole_bits, figures[i].plain_share,
        figures[i].obstacle ? 1 : 0, figures[i].confidence, figures[i].cheap_confidence);
  }
}

}  // namespace
