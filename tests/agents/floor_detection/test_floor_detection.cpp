// floor_detection without a camera (no `camera` section): on generated
// floors seen from above, active by its pitch alone, and without distances.
#include "descriptor.hpp"
#include "floor_detection_agent.hpp"
#include "surface_scenes.hpp"
#include "test_frame.hpp"

#include <gtest/gtest.h>

#include <optional>

namespace {

using monocle::agents::floor_detection::floor_detection_descriptor;
using monocle::agents::floor_detection::FloorDetectionAgent;
using monocle::test::DefaultParams;
using monocle::test::FloorStyle;
using monocle::test::TestFrame;

struct Outcome {
  float cheap_confidence = 0.0F;
  monocle_result result{};
};

Outcome run(const cv::Mat& image, std::optional<float> pitch,
            const DefaultParams& params = DefaultParams(floor_detection_descriptor())) {
  FloorDetectionAgent agent(monocle::sdk::Host(nullptr), params.params());
  const TestFrame frame(image, 0, 0.0, pitch);
  Outcome outcome;
  outcome.cheap_confidence = agent.evaluate_confidence(frame.frame());
  outcome.result.struct_size = sizeof(monocle_result);
  monocle::sdk::Result writer(outcome.result);
  agent.process(frame.frame(), writer);
  return outcome;
}

cv::Rect region_of(const monocle_result& result) {
  return {result.region.x, result.region.y, result.region.width, result.region.height};
}

class FloorFromAbove : public ::testing::TestWithParam<std::tuple<float, FloorStyle>> {};

TEST_P(FloorFromAbove, ObjectOnTheFloorIsAConfidentObstacleWhereItLies) {
  const auto [pitch, style] = GetParam();
  for (const uint64_t seed : {11U, 12U, 13U}) {
    const auto scene = monocle::test::floor_from_above(pitch, style, true, seed);
    const Outcome outcome = run(scene.image, pitch);
    EXPECT_EQ(outcome.result.obstacle, 1) << "seed " << seed;
    EXPECT_GE(outcome.result.confidence, 0.7F) << "seed " << seed;
    ASSERT_EQ(outcome.result.has_region, 1) << "seed " << seed;
    const cv::Rect region = region_of(outcome.result);
    const cv::Rect truth = *scene.object;
    // Most of the object is inside the region, and the region is mostly object.
    EXPECT_GE((region & truth).area(), truth.area() / 2) << "seed " << seed;
    EXPECT_GE((region & truth).area(), region.area() / 3) << "seed " << seed;
  }
}

TEST_P(FloorFromAbove, PlainFloorIsAConfidentNoObstacle) {
  const auto [pitch, style] = GetParam();
  for (const uint64_t seed : {21U, 22U, 23U}) {
    const auto scene = monocle::test::floor_from_above(pitch, style, false, seed);
    const Outcome outcome = run(scene.image, pitch);
    EXPECT_EQ(outcome.result.obstacle, 0) << "seed " << seed;
    EXPECT_GE(outcome.result.confidence, 0.7F) << "seed " << seed;
    EXPECT_EQ(outcome.result.has_region, 0) << "seed " << seed;
    EXPECT_EQ(outcome.result.has_distance, 0) << "no camera, no distance; seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(PitchAndFloor, FloorFromAbove,
                         ::testing::Combine(::testing::Values(-60.0F, -75.0F, -90.0F),
                                            ::testing::Values(FloorStyle::kPlain,
                                                              FloorStyle::kCarpet,
                                                              FloorStyle::kTiles)));

TEST(FloorDetection, LevelOrUnknownPitchIsNotConfident) {
  const auto scene = monocle::test::floor_from_above(-75.0, FloorStyle::kCarpet, true, 31);
  for (const std::optional<float> pitch :
       {std::optional<float>(0.0F), std::optional<float>(), std::optional<float>(10.0F)}) {
    const Outcome outcome = run(scene.image, pitch);
    EXPECT_LT(outcome.cheap_confidence, 0.2F);
    EXPECT_LT(outcome.result.confidence, 0.2F);
  }
}

// Without a camera and a pitch nothing says where the floor is: the agent
// answers "no obstacle" at confidence 0 without classifying the cells, and
// learns nothing from those frames (the floor memory of a later, pitched
// frame is what a fresh agent's would be).
TEST(FloorDetection, WithoutPitchOrCameraItAnswersNothingAndLearnsNothing) {
  const auto scene = monocle::test::floor_from_above(-75.0, FloorStyle::kCarpet, true, 41);
  const DefaultParams params(floor_detection_descriptor());
  FloorDetectionAgent agent(monocle::sdk::Host(nullptr), params.params());
  uint64_t sequence = 0;
  for (; sequence < 5; ++sequence) {
    const TestFrame frame(scene.image, sequence, 0.1 * static_cast<double>(sequence), std::nullopt);
    monocle_result result{};
    result.struct_size = sizeof(monocle_result);
    monocle::sdk::Result writer(result);
    agent.process(frame.frame(), writer);
    EXPECT_EQ(result.obstacle, 0);
    EXPECT_EQ(result.confidence, 0.0F);
    EXPECT_EQ(result.has_region, 0) << "no blob is looked for";
  }
  const TestFrame pitched(scene.image, sequence, 0.1 * static_cast<double>(sequence), -75.0F);
  monocle_result after_unknown{};
  after_unknown.struct_size = sizeof(monocle_result);
  monocle::sdk::Result writer(after_unknown);
  agent.process(pitched.frame(), writer);
  const Outcome fresh = run(scene.image, -75.0F, params);
  EXPECT_EQ(after_unknown.obstacle, fresh.result.obstacle);
  EXPECT_EQ(after_unknown.confidence, fresh.result.confidence);
  EXPECT_EQ(region_of(after_unknown), region_of(fresh.result));
}

TEST(FloorDetection, ConfidenceRisesWithDownwardPitch) {
  // The default active_pitch_deg.
  const double settings = 15.0;
  double previous = -1.0;
  for (double down = 20.0; down <= 90.0; down += 5.0) {
    const double confidence =
        monocle::agents::floor_detection::floor_view_confidence(settings, down);
    EXPECT_GT(confidence, previous) << down;
    previous = confidence;
  }
  EXPECT_GE(monocle::agents::floor_detection::floor_view_confidence(settings, 60.0), 0.75);
  EXPECT_DOUBLE_EQ(monocle::agents::floor_detection::floor_view_confidence(settings, 0.0), 0.0);
}

}  // namespace
