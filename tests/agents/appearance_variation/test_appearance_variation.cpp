// appearance_variation on generated scenes without a camera (no distance can
// be known: the proxy answer, said weakly): a plain view ahead is the proxy
// obstacle, clutter is not, and a floor view seen with a known downward
// pitch is not the agent's scene. With a camera: test_appearance_distance.
#include "appearance_variation_agent.hpp"
#include "descriptor.hpp"
#include "surface_scenes.hpp"
#include "test_frame.hpp"

#include <gtest/gtest.h>

#include "result_values.hpp"

#include <optional>
#include <string_view>

namespace {

using monocle::agents::appearance_variation::appearance_variation_descriptor;
using monocle::agents::appearance_variation::AppearanceVariationAgent;
using monocle::test::DefaultParams;
using monocle::test::TestFrame;

struct Outcome {
  float cheap_confidence = 0.0F;
  monocle_result result{};
};

double value_of(const monocle_result& result, std::string_view name) {
  const std::optional<double> value = monocle::test::find_value(result, name);
  if (!value.has_value()) ADD_FAILURE() << "no diagnostic value " << name;
  return value.value_or(0.0);
}

Outcome run(const cv::Mat& image, std::optional<float> pitch = std::nullopt,
            const DefaultParams& params = DefaultParams(appearance_variation_descriptor())) {
  AppearanceVariationAgent agent(monocle::sdk::Host(nullptr), params.params());
  const TestFrame frame(image, 0, 0.0, pitch);
  Outcome outcome;
  outcome.cheap_confidence = agent.evaluate_confidence(frame.frame());
  outcome.result.struct_size = sizeof(monocle_result);
  monocle::sdk::Result writer(outcome.result);
  agent.process(frame.frame(), writer);
  return outcome;
}

// Without a camera a plain wall may be 5 m or 0.5 m away: obstacle (the
// paper's cue) with a confidence that says so, above a varied view's.
TEST(AppearanceVariation, NoisyVignettedPlainWallIsTheProxyObstacleWithoutACamera) {
  for (const uint64_t seed : {1U, 2U, 3U}) {
    const Outcome outcome = run(monocle::test::plain_wall(170, 4.0, 0.25, seed));
    EXPECT_EQ(outcome.result.obstacle, 1) << "seed " << seed;
    EXPECT_GT(outcome.result.confidence, 0.25F) << "seed " << seed;
    EXPECT_LE(outcome.result.confidence, 0.3F) << "seed " << seed;
    EXPECT_FLOAT_EQ(outcome.cheap_confidence, outcome.result.confidence) << "seed " << seed;
    EXPECT_EQ(outcome.result.has_distance, 0) << "seed " << seed;
    EXPECT_LT(value_of(outcome.result, "entropy_central_bits"),
              value_of(outcome.result, "threshold_bits"));
    // The whole view is plain, so the region covers most of the frame.
    ASSERT_EQ(outcome.result.has_region, 1);
    EXPECT_GE(outcome.result.region.width * outcome.result.region.height,
              monocle::test::kSceneWidth * monocle::test::kSceneHeight / 2);
  }
}

TEST(AppearanceVariation, TexturedSceneIsNotAConfidentObstacle) {
  for (const uint64_t seed : {4U, 5U, 6U}) {
    const Outcome outcome = run(monocle::test::textured_scene(seed));
    EXPECT_EQ(outcome.result.obstacle, 0) << "seed " << seed;
    EXPECT_LE(outcome.result.confidence, 0.3F) << "seed " << seed;
    EXPECT_LE(outcome.cheap_confidence, 0.3F) << "seed " << seed;
    EXPECT_EQ(outcome.result.has_region, 0);
  }
}

TEST(AppearanceVariation, JudgesTheCentreAheadNotTheWholeFrame) {
  const Outcome outcome = run(monocle::test::wall_with_side_clutter(0.25, 7));
  EXPECT_EQ(outcome.result.obstacle, 1);
  EXPECT_GT(outcome.result.confidence, 0.25F);
  // A whole-frame histogram would have been fooled by the clutter.
  EXPECT_GT(value_of(outcome.result, "entropy_whole_bits"),
            value_of(outcome.result, "threshold_bits"));
  // The plain region lies between the cluttered side bands.
  ASSERT_EQ(outcome.result.has_region, 1);
  const monocle_rect& region = outcome.result.region;
  EXPECT_GE(region.x, monocle::test::kSceneWidth / 4 - 40);
  EXPECT_LE(region.x + region.width, monocle::test::kSceneWidth * 3 / 4 + 40);
  EXPECT_GE(region.width, monocle::test::kSceneWidth / 3);
}

TEST(AppearanceVariation, PlainFloorSeenFromAboveIsNotItsScene) {
  for (const float pitch : {-60.0F, -75.0F, -90.0F}) {
    const auto floor =
        monocle::test::floor_from_above(pitch, monocle::test::FloorStyle::kPlain, false, 8);
    const Outcome known = run(floor.image, pitch);
    EXPECT_LE(known.result.confidence, 0.3F) << "pitch " << pitch;
    EXPECT_LE(known.cheap_confidence, 0.3F) << "pitch " << pitch;
    // Without orientation the same picture looks like a wall: that is the
    // limit of the cue the pitch is there to cover.
    const Outcome unknown = run(floor.image);
    EXPECT_GT(unknown.result.confidence, known.result.confidence) << "pitch " << pitch;
  }
}

TEST(AppearanceVariation, LevelCameraKeepsFullConfidence) {
  const cv::Mat wall = monocle::test::plain_wall(170, 4.0, 0.25, 9);
  EXPECT_FLOAT_EQ(run(wall, 0.0F).result.confidence, run(wall).result.confidence);
}

TEST(AppearanceVariation, ConfidenceFallsAsCentralEntropyRises) {
  const auto settings = monocle::agents::appearance_variation::read_settings(
      DefaultParams(appearance_variation_descriptor()).params());
  namespace av = monocle::agents::appearance_variation;
  float previous = 1.0F;
  for (double bits = 0.0; bits <= 5.0; bits += 0.25) {
    const float confidence = av::appearance_confidence(
        settings, av::proxy_confidence(av::plain_surface_support(settings, bits, 0.0)),
        std::nullopt);
    EXPECT_LT(confidence, previous) << bits << " bits";
    previous = confidence;
  }
}

TEST(AppearanceVariation, BinCountAndThresholdAreParameters) {
  // With 256 bins and no smoothing, sensor noise alone spreads the plain
  // wall's histogram: the denoising defaults are what keep it an obstacle.
  DefaultParams raw(appearance_variation_descriptor());
  raw.set("histogram_bins", 256).set("blur_sigma", 0.0).set("working_width", 640);
  const cv::Mat wall = monocle::test::plain_wall(170, 6.0, 0.25, 10);
  EXPECT_EQ(run(wall, std::nullopt, raw).result.obstacle, 0);
  EXPECT_EQ(run(wall).result.obstacle, 1);
}

}  // namespace
