// The floor geometry every shipped agent turns rows into metres with
// (plugins/common/floor_geometry): a floor point at a known row gives its
// distance within 2 % with the camera level, pitched and rolled.
#include <monocle/plugins/common/floor_geometry.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using monocle::plugins::common::floor_camera_of;
using monocle::plugins::common::floor_distance_m;
using monocle::plugins::common::floor_point_depth_m;
using monocle::plugins::common::floor_point_m;
using monocle::plugins::common::FloorCamera;
using monocle::plugins::common::horizon_row;
using monocle::plugins::common::project_floor_point;

constexpr double kDegree = std::numbers::pi / 180.0;

// A 640x480 camera with a 60 degree horizontal field of view, as the host
// derives it from `camera: {hfov_deg: 60}`.
monocle_camera camera_abi(double height_m) {
  monocle_camera camera{};
  camera.struct_size = sizeof(camera);
  camera.height_m = height_m;
  camera.fx = 320.0 / std::tan(30.0 * kDegree);
  camera.fy = camera.fx;
  camera.cx = 320.0;
  camera.cy = 240.0;
  return camera;
}

monocle_frame frame_with(const monocle_camera& camera, float pitch_deg, float roll_deg) {
  monocle_frame frame{};
  frame.struct_size = sizeof(frame);
  frame.camera = &camera;
  frame.orientation_known = 1;
  frame.pitch_deg = pitch_deg;
  frame.roll_deg = roll_deg;
  return frame;
}

// The row at which a level camera h metres high sees the floor d metres
// ahead, by hand: v = cy + fy * h / d.
TEST(FloorGeometry, LevelCameraRowGivesItsDistance) {
  const monocle_camera abi = camera_abi(0.8);
  const FloorCamera camera = *floor_camera_of(frame_with(abi, 0.0F, 0.0F));
  for (const double distance : {1.0, 2.0, 4.5, 9.0}) {
    const double row = abi.cy + abi.fy * 0.8 / distance;
    EXPECT_NEAR(floor_distance_m(camera, {320.0, row}), distance, 0.02 * distance) << distance;
  }
  EXPECT_TRUE(std::isinf(floor_distance_m(camera, {320.0, 240.0})));  // the horizon
  EXPECT_TRUE(std::isinf(floor_distance_m(camera, {320.0, 100.0})));  // above it
  EXPECT_NEAR(horizon_row(camera, 320.0), 240.0, 1e-6);
}

// Pitched down by 30 degrees: the row of the floor point d ahead is where the
// ray's angle below the horizon is atan(h / d), by hand.
TEST(FloorGeometry, PitchedCameraRowGivesItsDistance) {
  const monocle_camera abi = camera_abi(1.2);
  const FloorCamera camera = *floor_camera_of(frame_with(abi, -30.0F, 0.0F));
  for (const double distance : {0.8, 1.5, 3.0, 6.0}) {
    const double below_axis = std::atan(1.2 / distance) - 30.0 * kDegree;
    const double row = abi.cy + abi.fy * std::tan(below_axis);
    EXPECT_NEAR(floor_distance_m(camera, {320.0, row}), distance, 0.02 * distance) << distance;
  }
  EXPECT_NEAR(horizon_row(camera, 320.0), 240.0 - abi.fy * std::tan(30.0 * kDegree), 1e-6);
}

// Depth along the optical axis: the forward distance when level; pitched
// down by p, Z cos p + h sin p (the floor straight under the axis is at the
// range h / sin p); roll does not change it.
TEST(FloorGeometry, FloorPointDepthIsAlongTheOpticalAxis) {
  const monocle_camera abi = camera_abi(1.2);
  const FloorCamera level = *floor_camera_of(frame_with(abi, 0.0F, 0.0F));
  EXPECT_NEAR(floor_point_depth_m(level, {0.3, 2.5}), 2.5, 1e-9);
  for (const float roll : {0.0F, 10.0F}) {
    const FloorCamera pitched = *floor_camera_of(frame_with(abi, -60.0F, roll));
    EXPECT_NEAR(floor_point_depth_m(pitched, {0.0, 0.5}),
                0.5 * std::cos(60.0 * kDegree) + 1.2 * std::sin(60.0 * kDegree), 1e-9)
        << roll;
    const double on_axis = 1.2 / std::tan(60.0 * kDegree);
    EXPECT_NEAR(floor_point_depth_m(pitched, {0.0, on_axis}), 1.2 / std::sin(60.0 * kDegree), 1e-9)
        << roll;
  }
}

// Rolled by 10 degrees clockwise (and pitched): a floor point off the image
// centre line, projected by rotating by hand, comes back at its distance.
TEST(FloorGeometry, RolledCameraPointGivesItsDistance) {
  const monocle_camera abi = camera_abi(0.5);
  const FloorCamera camera = *floor_camera_of(frame_with(abi, -15.0F, 10.0F));
  const double pitch = 15.0 * kDegree;
  const double roll = 10.0 * kDegree;
  for (const double lateral : {-0.6, 0.0, 0.4}) {
    for (const double distance : {1.0, 2.5, 5.0}) {
      // World (X right, Y down, Z forward) to the pitched camera, then the roll.
      const double y_p = 0.5 * std::cos(pitch) - distance * std::sin(pitch);
      const double z_p = 0.5 * std::sin(pitch) + distance * std::cos(pitch);
      const double x_c = lateral * std::cos(roll) + y_p * std::sin(roll);
      const double y_c = -lateral * std::sin(roll) + y_p * std::cos(roll);
      const cv::Point2d pixel(abi.cx + abi.fx * x_c / z_p, abi.cy + abi.fy * y_c / z_p);
      EXPECT_NEAR(floor_distance_m(camera, pixel), distance, 0.02 * distance)
          << lateral << " " << distance;
      const auto back = floor_point_m(camera, pixel);
      ASSERT_TRUE(back.has_value());
      EXPECT_NEAR(back->x, lateral, 0.02 * distance);
    }
  }
  // Rolled clockwise (seen from behind), the camera's right side dips, so
  // the world's horizon appears higher at the right of the image.
  EXPECT_LT(horizon_row(camera, 600.0), horizon_row(camera, 40.0));
}

TEST(FloorGeometry, ProjectionAndBackProjectionAgreeWithDistortion) {
  monocle_camera abi = camera_abi(1.0);
  abi.k1 = -0.2;
  abi.k2 = 0.05;
  const FloorCamera camera = *floor_camera_of(frame_with(abi, -10.0F, -5.0F));
  for (const double lateral : {-1.0, 0.0, 1.0}) {
    for (const double distance : {1.5, 3.0, 8.0}) {
      const auto pixel = project_floor_point(camera, {lateral, distance});
      ASSERT_TRUE(pixel.has_value());
      EXPECT_NEAR(floor_distance_m(camera, *pixel), distance, 0.005 * distance);
    }
  }
}

TEST(FloorGeometry, NoCameraMeansNoGeometryAndUnknownOrientationIsLevel) {
  monocle_frame frame{};
  frame.struct_size = sizeof(frame);
  EXPECT_FALSE(floor_camera_of(frame).has_value());
  const monocle_camera abi = camera_abi(1.0);
  frame.camera = &abi;
  const auto camera = floor_camera_of(frame);
  ASSERT_TRUE(camera.has_value());
  EXPECT_FALSE(camera->orientation_known);
  EXPECT_EQ(camera->pitch_rad, 0.0);
}

}  // namespace
