// floor_detection with the frame's camera: on a rendered floor plane with a
// box at a known distance, level and pitched, the distance ahead within
// ~10 %, the free-space boundary infinite where the floor is clear, the
// danger rule applied; without a camera, no distance.
#include "default_params.hpp"
#include "descriptor.hpp"
#include "floor_detection_agent.hpp"
#include "floor_plane_scene.hpp"
#include "test_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

namespace {

using monocle::agents::floor_detection::floor_detection_descriptor;
using monocle::agents::floor_detection::FloorDetectionAgent;
using monocle::test::BoxOnFloor;
using monocle::test::DefaultParams;
using monocle::test::TestFrame;

const cv::Size kSize(320, 240);

struct Outcome {
  float cheap_confidence = 0.0F;
  monocle_result result{};
};

// A short approach: `frames` views of the same scene with the box nearing
// from `start_m` at `speed_mps` (15 frames per second), so the exemplar
// memory and the distance track see a few frames as they would in a clip.
// Returns the result of the last frame.
Outcome approach(double height_m, double pitch_deg, double start_m, double speed_mps, int frames,
                 bool with_camera, double danger_m = 1.0, double lateral_m = 0.0) {
  const DefaultParams params(floor_detection_descriptor());
  FloorDetectionAgent agent(monocle::sdk::Host(nullptr), params.params());
  const monocle_camera camera = monocle::test::camera_for(kSize, height_m, 60.0);
  const monocle_danger danger{sizeof(monocle_danger), danger_m, 2.0};
  Outcome run;
  for (int i = 0; i < frames; ++i) {
    const double t = i / 15.0;
    const std::optional<BoxOnFloor> box =
        start_m > 0.0 ? std::optional<BoxOnFloor>(
                            BoxOnFloor{start_m - speed_mps * t, lateral_m, 0.5, 0.4, 0.4})
                      : std::nullopt;
    const cv::Mat image = monocle::test::floor_plane_scene(camera, kSize, pitch_deg, box, 5);
    const TestFrame test_frame(image, static_cast<uint64_t>(i), t, static_cast<float>(pitch_deg));
    monocle_frame frame = test_frame.frame();
    frame.camera = with_camera ? &camera : nullptr;
    frame.danger = &danger;
    run.cheap_confidence = agent.evaluate_confidence(frame);
    run.result = monocle_result{};
    run.result.struct_size = sizeof(monocle_result);
    monocle::sdk::Result writer(run.result);
    agent.process(frame, writer);
  }
  return run;
}

double last_distance(double start_m, double speed_mps, int frames) {
  return start_m - speed_mps * (frames - 1) / 15.0;
}

TEST(FloorFreeSpace, LevelCameraSaysHowFarTheBoxIs) {
  for (const double start : {2.4, 3.0}) {
    const Outcome run = approach(0.5, 0.0, start, 0.0, 6, true);
    ASSERT_EQ(run.result.has_distance, 1) << start;
    EXPECT_NEAR(run.result.distance_m, start, 0.1 * start) << start;
    EXPECT_EQ(run.result.obstacle, 0) << "farther than the danger distance; " << start;
    EXPECT_EQ(run.result.has_region, 1) << start;
    EXPECT_GE(run.result.confidence, 0.5F) << start;
  }
}

// The distance is the contact's depth along the optical axis (the labels'
// and a TTC's measure): for a pitched camera more than the forward distance.
double contact_depth(double height_m, double pitch_deg, double forward_m) {
  const double down = -pitch_deg * 3.14159265358979 / 180.0;
  return forward_m * std::cos(down) + height_m * std::sin(down);
}

TEST(FloorFreeSpace, PitchedCameraSaysHowFarTheBoxIs) {
  for (const double pitch : {-20.0, -35.0}) {
    const Outcome run = approach(0.8, pitch, 1.6, 0.0, 6, true);
    const double depth = contact_depth(0.8, pitch, 1.6);
    ASSERT_EQ(run.result.has_distance, 1) << pitch;
    EXPECT_NEAR(run.result.distance_m, depth, 0.1 * depth) << pitch;
    EXPECT_GE(run.result.confidence, 0.5F) << pitch;
  }
}

TEST(FloorFreeSpace, NearerThanTheDangerDistanceIsAnObstacle) {
  const Outcome run = approach(0.8, -35.0, 1.6, 0.0, 6, true, 2.0);
  ASSERT_EQ(run.result.has_distance, 1);
  EXPECT_EQ(run.result.obstacle, 1) << run.result.distance_m;
}

TEST(FloorFreeSpace, ClosingBoxGetsATimeToContact) {
  const int frames = 15;
  const Outcome run = approach(0.5, 0.0, 3.2, 1.0, frames, true, 0.5);
  const double truth = last_distance(3.2, 1.0, frames);
  ASSERT_EQ(run.result.has_distance, 1);
  EXPECT_NEAR(run.result.distance_m, truth, 0.12 * truth);
  ASSERT_EQ(run.result.has_ttc, 1);
  EXPECT_NEAR(run.result.ttc_s, truth / 1.0, 0.35 * truth);
  EXPECT_EQ(run.result.obstacle, run.result.ttc_s < 2.0 ? 1 : 0);
}

TEST(FloorFreeSpace, ClearFloorIsFreeAsFarAsSeen) {
  for (const double pitch : {0.0, -15.0}) {
    const Outcome run = approach(0.5, pitch, 0.0, 0.0, 6, true);
    EXPECT_EQ(run.result.obstacle, 0) << pitch;
    ASSERT_EQ(run.result.has_distance, 1) << pitch;
    EXPECT_TRUE(std::isinf(run.result.distance_m)) << pitch << ": " << run.result.distance_m;
    ASSERT_EQ(run.result.free_space_count, 16U) << pitch;
    for (uint32_t bin = 0; bin < run.result.free_space_count; ++bin) {
      EXPECT_TRUE(std::isinf(run.result.free_space_m[bin]))
          << pitch << " bin " << bin << ": " << run.result.free_space_m[bin];
    }
    EXPECT_GE(run.result.confidence, 0.5F) << pitch;
  }
}

TEST(FloorFreeSpace, BoxOffThePathLeavesThePathFreeButNotItsColumns) {
  const Outcome run = approach(0.5, 0.0, 2.4, 0.0, 6, true, 1.0, -1.0);
  ASSERT_EQ(run.result.has_distance, 1);
  EXPECT_TRUE(std::isinf(run.result.distance_m)) << run.result.distance_m;
  ASSERT_EQ(run.result.free_space_count, 16U);
  // The box stands left of the path: the leftmost bins end at it, the right half is free.
  float left_nearest = INFINITY;
  for (uint32_t bin = 0; bin < 8; ++bin) {
    left_nearest = std::min(left_nearest, run.result.free_space_m[bin]);
  }
  EXPECT_NEAR(left_nearest, 2.4, 0.5);
  for (uint32_t bin = 10; bin < 16; ++bin) EXPECT_TRUE(std::isinf(run.result.free_space_m[bin]));
}

TEST(FloorFreeSpace, PitchedTexturedFloorWithoutObjectIsClear) {
  // Steeply down over a textured floor: the far floor looks finer than the
  // strip, yet it is floor; a moving camera over a few frames.
  for (const double pitch : {-45.0, -60.0}) {
    const Outcome run = approach(0.9, pitch, 0.0, 0.0, 8, true);
    EXPECT_EQ(run.result.obstacle, 0) << pitch << ": " << run.result.distance_m;
    EXPECT_GE(run.result.confidence, 0.5F) << pitch;
  }
}

TEST(FloorFreeSpace, WeakGroundsLowerTheConfidence) {
  using monocle::agents::floor_detection::floor_grounds;
  using monocle::agents::floor_detection::floor_quality;
  const monocle::agents::floor_detection::FloorEvidence sound{.floor_seen_share = 0.5};
  EXPECT_DOUBLE_EQ(floor_grounds(sound), 1.0);
  auto unchecked = sound;
  unchecked.memory_checked = false;  // first frame, or the memory just ran empty
  auto strip = sound;
  strip.strip_unlike_share = 0.6;  // an obstacle may stand in the strip
  auto bound = sound;
  bound.contact_below_image = true;  // the distance is only the image bottom's
  for (const auto& weak : {unchecked, strip, bound}) {
    EXPECT_LT(floor_quality(weak), 0.75 * floor_quality(sound));
  }
  auto all = unchecked;
  all.strip_unlike_share = 1.0;
  all.contact_below_image = true;
  EXPECT_LT(floor_grounds(all), 0.2);
}

TEST(FloorFreeSpace, ObstacleBelowTheImageIsLessSure) {
  // Level camera 0.5 m high: the image's bottom edge sees the floor 1.16 m
  // ahead, so a box approached to 1.08 m hides its contact below the image.
  const Outcome clear = approach(0.5, 0.0, 0.0, 0.0, 15, true);
  const Outcome near = approach(0.5, 0.0, 2.2, 1.2, 15, true);
  EXPECT_EQ(near.result.obstacle, 1);
  EXPECT_LT(near.result.confidence, 0.8F * clear.result.confidence)
      << near.result.confidence << " vs " << clear.result.confidence;
}

TEST(FloorFreeSpace, WithoutACameraThereIsNoDistance) {
  const Outcome level = approach(0.5, 0.0, 2.4, 0.0, 3, false);
  EXPECT_EQ(level.result.has_distance, 0);
  EXPECT_EQ(level.result.free_space_count, 0U);
  EXPECT_LT(level.result.confidence, 0.2F) << "level, no camera: the paper's agent is off";
  EXPECT_LT(level.cheap_confidence, 0.2F);
}

TEST(FloorFreeSpace, CheapConfidenceFollowsTheView) {
  // Looking up at the ceiling: no floor in view.
  const Outcome up = approach(0.5, 40.0, 0.0, 0.0, 2, true);
  EXPECT_LT(up.cheap_confidence, 0.1F);
  EXPECT_LT(up.result.confidence, 0.1F);
  const Outcome level = approach(0.5, 0.0, 0.0, 0.0, 3, true);
  EXPECT_GE(level.cheap_confidence, 0.4F);
}

}  // namespace
