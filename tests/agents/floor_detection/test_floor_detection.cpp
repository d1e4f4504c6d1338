// floor_detection on generated floors seen from above, and its pitch-based
// activation.
#include "descriptor.hpp"
#include "floor_detection_agent.hpp"
#include "surface_scenes.hpp"
#include "test_frame.hpp"

#include <gtest/gtest.h>

#include "result_values.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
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

std::optional<double> value_of(const monocle_result& result, const char* name) {
  return monocle::test::find_value(result, name);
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

TEST(FloorDetection, ConfidenceRisesWithDownwardPitch) {
  const auto settings = monocle::agents::floor_detection::read_settings(
      DefaultParams(floor_detection_descriptor()).params());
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

using monocle::agents::floor_detection::floor_distance_m;

TEST(FloorDistance, RowToDistanceAtKnownGeometry) {
  // 240 rows, 46.83 deg vertical field of view (the scene generator's camera).
  const double focal = 120.0 / std::tan(46.83 / 2.0 * std::numbers::pi / 180.0);
  // Optical axis: the pitch alone.
  EXPECT_NEAR(floor_distance_m(120.0, 240.0, 60.0, 0.8, 46.83),
              0.8 / std::tan(60.0 * std::numbers::pi / 180.0), 1e-9);
  EXPECT_NEAR(floor_distance_m(120.0, 240.0, 45.0, 1.0, 46.83), 1.0, 1e-9);
  // Bottom edge: the pitch plus half the field of view.
  EXPECT_NEAR(floor_distance_m(240.0, 240.0, 60.0, 0.8, 46.83),
              0.8 / std::tan(60.0 * std::numbers::pi / 180.0 + std::atan(120.0 / focal)), 1e-9);
  // Top edge of a 30 deg pitched camera with a 60 deg field of view: the horizon.
  EXPECT_EQ(floor_distance_m(0.0, 100.0, 30.0, 1.0, 60.0), std::numeric_limits<double>::infinity());
  EXPECT_NEAR(floor_distance_m(100.0, 100.0, 30.0, 1.0, 60.0),
              1.0 / std::tan(60.0 * std::numbers::pi / 180.0), 1e-9);
  // Scales with the camera height.
  EXPECT_NEAR(floor_distance_m(150.0, 240.0, 50.0, 2.0, 46.83),
              2.0 * floor_distance_m(150.0, 240.0, 50.0, 1.0, 46.83), 1e-9);
}

TEST(FloorDistance, NearerDownTheImageInfiniteAboveTheHorizon) {
  for (const double down : {0.0, 15.0, 45.0, 60.0, 75.0}) {
    double previous = std::numeric_limits<double>::infinity();
    bool finite_seen = false;
    for (int row = 0; row <= 240; row += 4) {
      const double d = floor_distance_m(row, 240.0, down, 0.8, 46.83);
      EXPECT_GE(d, 0.0) << down << " " << row;
      if (std::isfinite(d)) {
        finite_seen = true;
        // Strictly nearer down the image, until the rays look behind the camera (0).
        if (previous > 0.0) {
          EXPECT_LT(d, previous) << down << " " << row;
        } else {
          EXPECT_EQ(d, 0.0) << down << " " << row;
        }
      } else {
        EXPECT_FALSE(finite_seen) << "infinite below a finite row, " << down << " " << row;
      }
      previous = d;
    }
    EXPECT_TRUE(finite_seen) << down;
  }
  // Level camera: the upper half of the image and the centre row see no floor.
  for (int row = 0; row <= 120; row += 10) {
    EXPECT_EQ(floor_distance_m(row, 240.0, 0.0, 0.8, 46.83),
              std::numeric_limits<double>::infinity())
        << row;
  }
  // Straight down (and rows beyond, which look behind the camera): at the robot's feet.
  EXPECT_DOUBLE_EQ(floor_distance_m(120.0, 240.0, 90.0, 0.8, 46.83), 0.0);
  EXPECT_DOUBLE_EQ(floor_distance_m(200.0, 240.0, 90.0, 0.8, 46.83), 0.0);
  EXPECT_GT(floor_distance_m(40.0, 240.0, 90.0, 0.8, 46.83), 0.0);
}

// The same view of an object on the floor, once from the default camera
// height (the object's nearest row ~0.45 m ahead) and once from 5 m up
// (~2.8 m ahead): found both times, an obstacle only when near.
TEST(FloorDetection, FarBlobIsReportedButNotAnObstacle) {
  for (const uint64_t seed : {41U, 42U, 43U}) {
    const auto scene = monocle::test::floor_from_above(-60.0, FloorStyle::kCarpet, true, seed);
    const Outcome near = run(scene.image, -60.0F);
    DefaultParams high(floor_detection_descriptor());
    high.set(monocle::agents::floor_detection::keys::kCameraHeight, 5.0);
    const Outcome far = run(scene.image, -60.0F, high);

    EXPECT_EQ(near.result.obstacle, 1) << "seed " << seed;
    const auto near_distance = value_of(near.result, "distance_m");
    ASSERT_TRUE(near_distance.has_value()) << "seed " << seed;
    EXPECT_GT(*near_distance, 0.2) << "seed " << seed;
    EXPECT_LT(*near_distance, 1.5) << "seed " << seed;

    EXPECT_EQ(far.result.obstacle, 0) << "seed " << seed;
    EXPECT_EQ(far.result.has_ttc, 0) << "seed " << seed;
    const auto far_distance = value_of(far.result, "distance_m");
    ASSERT_TRUE(far_distance.has_value()) << "seed " << seed;
    EXPECT_GT(*far_distance, 1.5) << "seed " << seed;
    EXPECT_NEAR(*far_distance, *near_distance * 5.0 / 0.8, 1e-6) << "seed " << seed;
    // Still found, where it lies, and as sure of "not in the way" as of "in the way".
    ASSERT_EQ(far.result.has_region, 1) << "seed " << seed;
    const cv::Rect region = region_of(far.result);
    EXPECT_GE((region & *scene.object).area(), scene.object->area() / 2) << "seed " << seed;
    EXPECT_FLOAT_EQ(far.result.confidence, near.result.confidence) << "seed " << seed;
    EXPECT_GE(far.result.confidence, 0.7F) << "seed " << seed;
  }
}

// A gate of 0 is off: the far object is an obstacle again.
TEST(FloorDetection, ZeroDangerDistanceDisablesTheGate) {
  const auto scene = monocle::test::floor_from_above(-60.0, FloorStyle::kCarpet, true, 44);
  DefaultParams params(floor_detection_descriptor());
  params.set(monocle::agents::floor_detection::keys::kCameraHeight, 5.0);
  EXPECT_EQ(run(scene.image, -60.0F, params).result.obstacle, 0);
  params.set(monocle::agents::floor_detection::keys::kDangerDistance, 0.0);
  EXPECT_EQ(run(scene.image, -60.0F, params).result.obstacle, 1);
}

}  // namespace
