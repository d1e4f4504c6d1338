// appearance_variation says how near a plain surface is: a plain wall
// rendered standing on a textured floor at a known distance, seen by a level
// camera of known height, is placed within 10 % from where it meets the
// floor; far away it is a confident "clear", near it is an obstacle; while
// approaching, the distance is carried forward once the foot leaves the
// view; hazy foliage is not one plain surface; without a camera the agent
// gives no distance and little confidence.
#include "appearance_variation_agent.hpp"
#include "descriptor.hpp"
#include "surface_scenes.hpp"
#include "test_frame.hpp"

#include <monocle/plugins/common/floor_geometry.hpp>

#include <gtest/gtest.h>

#include "result_values.hpp"

#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <string_view>

namespace {

namespace av = monocle::agents::appearance_variation;
using monocle::test::DefaultParams;
using monocle::test::TestFrame;

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr uint8_t kWallGray = 175;

// A 640x480 camera with a 60 degree horizontal field of view, level.
monocle_camera level_camera(double height_m) {
  monocle_camera camera{};
  camera.struct_size = sizeof(camera);
  camera.height_m = height_m;
  camera.fx = monocle::test::kSceneWidth / 2.0 / std::tan(30.0 * kDegree);
  camera.fy = camera.fx;
  camera.cx = monocle::test::kSceneWidth / 2.0;
  camera.cy = monocle::test::kSceneHeight / 2.0;
  return camera;
}

monocle_danger danger(double distance_m, double ttc_s) {
  monocle_danger rule{};
  rule.struct_size = sizeof(rule);
  rule.distance_m = distance_m;
  rule.ttc_s = ttc_s;
  return rule;
}

// The image row where the level camera sees the floor `distance_m` ahead,
// through the same geometry the agent uses.
double foot_row(const monocle_camera& abi, double distance_m) {
  monocle_frame frame{};
  frame.struct_size = sizeof(frame);
  frame.camera = &abi;
  const auto camera = monocle::plugins::common::floor_camera_of(frame);
  return monocle::plugins::common::project_floor_point(*camera, {0.0, distance_m})->y;
}

double value_of(const monocle_result& result, std::string_view name) {
  const std::optional<double> value = monocle::test::find_value(result, name);
  if (!value.has_value()) ADD_FAILURE() << "no diagnostic value " << name;
  return value.value_or(0.0);
}

// One agent fed frames in order, each optionally with a camera and a rule.
class AgentRun {
 public:
  AgentRun() : params_(av::appearance_variation_descriptor()) {
    agent_ = std::make_unique<av::AppearanceVariationAgent>(monocle::sdk::Host(nullptr),
                                                            params_.params());
  }

  monocle_result step(const cv::Mat& image, double t_s, const monocle_camera* camera,
                      const monocle_danger* rule, float* cheap_confidence = nullptr) {
    const TestFrame test_frame(image, sequence_++, t_s, 0.0F);
    monocle_frame frame = test_frame.frame();
    frame.camera = camera;
    frame.danger = rule;
    const float cheap = agent_->evaluate_confidence(frame);
    if (cheap_confidence != nullptr) *cheap_confidence = cheap;
    monocle_result result{};
    result.struct_size = sizeof(result);
    monocle::sdk::Result writer(result);
    agent_->process(frame, writer);
    return result;
  }

 private:
  DefaultParams params_;
  std::unique_ptr<av::AppearanceVariationAgent> agent_;
  uint64_t sequence_ = 0;
};

TEST(AppearanceDistance, WallFootGivesItsDistanceWithinTenPercent) {
  for (const auto& [height, distance] :
       {std::pair{1.0, 3.0}, std::pair{1.0, 5.0}, std::pair{0.5, 2.0}, std::pair{0.3, 0.8}}) {
    const monocle_camera camera = level_camera(height);
    const monocle_danger rule = danger(1.0, 0.0);
    const cv::Mat image =
        monocle::test::wall_above_textured_floor(foot_row(camera, distance), kWallGray, 11);
    AgentRun run;
    const monocle_result result = run.step(image, 0.0, &camera, &rule);
    ASSERT_EQ(result.has_distance, 1) << height << " m high, wall at " << distance << " m";
    EXPECT_NEAR(result.distance_m, distance, 0.1 * distance) << height << " m high";
    EXPECT_EQ(value_of(result, "estimate_source"),
              static_cast<double>(av::EstimateSource::kContact));
    ASSERT_EQ(result.has_region, 1);
  }
}

TEST(AppearanceDistance, FarPlainWallIsAConfidentClear) {
  const monocle_camera camera = level_camera(1.0);
  const monocle_danger rule = danger(1.0, 2.0);
  const cv::Mat image =
      monocle::test::wall_above_textured_floor(foot_row(camera, 5.0), kWallGray, 12);
  AgentRun run;
  float cheap = 0.0F;
  const monocle_result result = run.step(image, 0.0, &camera, &rule, &cheap);
  EXPECT_EQ(result.obstacle, 0);
  EXPECT_GE(result.confidence, 0.7F);
  EXPECT_FLOAT_EQ(cheap, result.confidence);
}

TEST(AppearanceDistance, NearPlainWallIsAConfidentObstacle) {
  const monocle_camera camera = level_camera(0.3);
  const monocle_danger rule = danger(1.0, 0.0);
  const cv::Mat image =
      monocle::test::wall_above_textured_floor(foot_row(camera, 0.75), kWallGray, 13);
  AgentRun run;
  const monocle_result result = run.step(image, 0.0, &camera, &rule);
  EXPECT_EQ(result.obstacle, 1);
  EXPECT_GE(result.confidence, 0.7F);
  ASSERT_EQ(result.has_distance, 1);
  EXPECT_NEAR(result.distance_m, 0.75, 0.075);
}

// Walking at 1 m/s towards the wall, 10 frames a second, camera 1 m high:
// the foot leaves the view at 2.3 m; the distance and TTC go on from the
// track, and the wall becomes an obstacle by the TTC rule below 2 m.
TEST(AppearanceDistance, ApproachKeepsDistanceAndTtcOnceTheFootLeavesTheView) {
  const monocle_camera camera = level_camera(1.0);
  const monocle_danger rule = danger(1.0, 2.0);
  const double bottom = monocle::plugins::common::floor_distance_m(
      *monocle::plugins::common::floor_camera_of([&] {
        monocle_frame frame{};
        frame.struct_size = sizeof(frame);
        frame.camera = &camera;
        return frame;
      }()),
      {camera.cx, static_cast<double>(monocle::test::kSceneHeight)});
  AgentRun run;
  constexpr double kSpeed = 1.0;
  constexpr double kStart = 5.0;
  for (int index = 0; index <= 40; ++index) {
    const double t = index * 0.1;
    const double distance = kStart - kSpeed * t;
    // Beyond the bottom row the picture is wall only.
    const double row =
        distance > bottom ? foot_row(camera, distance) : monocle::test::kSceneHeight + 10.0;
    const cv::Mat image = monocle::test::wall_above_textured_floor(row, kWallGray, 20 + index);
    const monocle_result result = run.step(image, t, &camera, &rule);
    ASSERT_EQ(result.has_distance, 1) << "t " << t;
    EXPECT_NEAR(result.distance_m, distance, 0.1 * distance) << "t " << t;
    if (index >= 10) {
      ASSERT_EQ(result.has_ttc, 1) << "t " << t;
      EXPECT_NEAR(result.ttc_s, distance / kSpeed, 0.2 * distance / kSpeed) << "t " << t;
    }
    if (distance < 1.8) {
      EXPECT_EQ(result.obstacle, 1) << "t " << t;
    } else if (distance > 2.2 * kSpeed + 0.3) {
      EXPECT_EQ(result.obstacle, 0) << "t " << t;
    }
  }
}

// Plain everywhere, above the horizon too, with the floor at the bottom row
// 0.69 m ahead: an upright surface nearer than that, as sure as a foot seen.
TEST(AppearanceDistance, PlainViewOfALowCameraIsANearWall) {
  const monocle_camera camera = level_camera(0.3);
  const monocle_danger rule = danger(1.0, 2.0);
  AgentRun run;
  const monocle_result result =
      run.step(monocle::test::plain_wall(170, 4.0, 0.25, 15), 0.0, &camera, &rule);
  EXPECT_EQ(result.obstacle, 1);
  EXPECT_GE(result.confidence, 0.7F);
  ASSERT_EQ(result.has_distance, 1);
  EXPECT_LE(result.distance_m, 0.7);
}

// The same view from 1 m up: the floor at the bottom row is 2.3 m ahead, so
// the wall may be anywhere nearer; with nothing seen before, the agent says
// it does not know (the proxy answer, weakly).
TEST(AppearanceDistance, PlainViewOfAHighCameraIsUnknownDistance) {
  const monocle_camera camera = level_camera(1.0);
  const monocle_danger rule = danger(1.0, 2.0);
  AgentRun run;
  const monocle_result result =
      run.step(monocle::test::plain_wall(170, 4.0, 0.25, 16), 0.0, &camera, &rule);
  EXPECT_EQ(result.has_distance, 0);
  EXPECT_LE(result.confidence, 0.3F);
}

TEST(AppearanceDistance, HazyFoliageIsNotOnePlainSurface) {
  const monocle_camera camera = level_camera(1.0);
  const monocle_danger rule = danger(1.0, 2.0);
  for (const uint64_t seed : {31U, 32U, 33U}) {
    AgentRun run;
    const monocle_result result = run.step(monocle::test::hazy_foliage(seed), 0.0, &camera, &rule);
    // Low entropy: the histogram alone would call it plain...
    EXPECT_LT(value_of(result, "entropy_central_bits"), value_of(result, "threshold_bits"))
        << "seed " << seed;
    // ...but its small edges keep the cells from forming one plain surface.
    EXPECT_LT(value_of(result, "plain_central_share"), 0.2) << "seed " << seed;
    EXPECT_EQ(result.obstacle, 0) << "seed " << seed;
    EXPECT_EQ(result.has_distance, 0) << "seed " << seed;
  }
}

TEST(AppearanceDistance, WithoutCameraNoDistanceAndLittleConfidence) {
  const monocle_camera camera = level_camera(1.0);
  const cv::Mat image =
      monocle::test::wall_above_textured_floor(foot_row(camera, 5.0), kWallGray, 14);
  AgentRun run;
  float cheap = 0.0F;
  const monocle_result result = run.step(image, 0.0, nullptr, nullptr, &cheap);
  EXPECT_EQ(result.has_distance, 0);
  EXPECT_EQ(result.has_ttc, 0);
  // The proxy answer: a plain view ahead, said weakly.
  EXPECT_EQ(result.obstacle, 1);
  EXPECT_LE(result.confidence, 0.3F);
  EXPECT_FLOAT_EQ(cheap, result.confidence);
  EXPECT_EQ(value_of(result, "has_camera"), 0.0);
}

}  // namespace
