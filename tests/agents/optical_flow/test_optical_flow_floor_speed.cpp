// optical_flow's distance without a speed sensor: the forward speed from the
// floor's flow and the known camera height (floor_speed.*), on a rendered
// textured floor the camera moves over at a known speed, level and pitched
// down; a box ahead approached gets distance = floor speed x TTC and is an
// obstacle nearer than the danger distance; no camera, no floor speed.
#include "flow_harness.hpp"

#include <floor_plane_scene.hpp>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

namespace {

using monocle::test::BoxOnFloor;
using monocle::test::FlowContext;
using monocle::test::FlowStep;
using monocle::test::SceneFrame;

const cv::Size kSize(320, 240);
constexpr double kFps = 30.0;
constexpr double kHfovDeg = 60.0;
// Estimates from here on have a full baseline and a full smoothing window.
constexpr double kSettledS = 0.8;

struct Drive {
  double height_m = 0.6;
  double pitch_deg = 0.0;
  double speed_mps = 1.0;
  int frames = 36;
  std::optional<double> box_start_m;  // a box straight ahead, this far at t = 0
};

Drive driving(double height_m, double pitch_deg, double speed_mps, int frames,
              std::optional<double> box_start_m = std::nullopt) {
  Drive drive;
  drive.height_m = height_m;
  drive.pitch_deg = pitch_deg;
  drive.speed_mps = speed_mps;
  drive.frames = frames;
  drive.box_start_m = box_start_m;
  return drive;
}

double box_distance_at(const Drive& drive, double t) {
  return *drive.box_start_m - drive.speed_mps * t;
}

std::vector<SceneFrame> render(const Drive& drive) {
  const monocle_camera camera = monocle::test::camera_for(kSize, drive.height_m, kHfovDeg);
  std::vector<SceneFrame> frames;
  for (int k = 0; k < drive.frames; ++k) {
    const double t = k / kFps;
    std::optional<BoxOnFloor> box;
    if (drive.box_start_m.has_value()) {
      // Taller than the camera, so the heading (on the horizon) lies on it.
      box = BoxOnFloor{box_distance_at(drive, t), 0.0, 0.7, drive.height_m + 0.3, 0.4, true};
    }
    const cv::Mat bgr = monocle::test::floor_plane_scene(camera, kSize, drive.pitch_deg, box, 11,
                                                         drive.speed_mps * t);
    SceneFrame frame;
    cv::cvtColor(bgr, frame.image, cv::COLOR_BGR2GRAY);
    frame.timestamp_s = t;
    frame.true_ttc_s = box.has_value() ? box->distance_m / drive.speed_mps
                                       : std::numeric_limits<double>::infinity();
    frames.push_back(frame);
  }
  return frames;
}

FlowContext context_of(const Drive& drive, bool with_camera, double danger_distance_m = 1.0) {
  FlowContext context;
  context.danger = monocle_danger{sizeof(monocle_danger), danger_distance_m, 0.0};
  if (with_camera) {
    context.camera = monocle::test::camera_for(kSize, drive.height_m, kHfovDeg);
    context.pitch_deg = static_cast<float>(drive.pitch_deg);
  }
  return context;
}

double time_of(const FlowStep& step) {
  return static_cast<double>(step.frame) / kFps;
}

// The estimates of a drive from kSettledS on.
std::vector<FlowStep> settled_run(const Drive& drive, const FlowContext& context) {
  const monocle::test::FlowParams defaults;
  std::vector<FlowStep> kept;
  for (const FlowStep& step :
       monocle::test::estimates_of(monocle::test::run_flow(render(drive), defaults, 1, context))) {
    if (time_of(step) >= kSettledS) kept.push_back(step);
  }
  return kept;
}

void expect_floor_speed(const Drive& drive) {
  const std::vector<FlowStep> steps = settled_run(drive, context_of(drive, true));
  ASSERT_FALSE(steps.empty());
  for (const FlowStep& step : steps) {
    const double speed = step.value("floor_speed_mps");
    std::printf("frame %zu: floor speed %.3f m/s (%d floor points)\n", step.frame, speed,
                static_cast<int>(step.value("floor_points")));
    EXPECT_NEAR(speed, drive.speed_mps, 0.1 * drive.speed_mps) << "frame " << step.frame;
    EXPECT_GE(step.value("floor_points"), 12.0) << "frame " << step.frame;
  }
}

TEST(OpticalFlowFloorSpeed, LevelCameraMeasuresItsForwardSpeed) {
  expect_floor_speed(driving(0.6, 0.0, 1.0, 36));
}

TEST(OpticalFlowFloorSpeed, PitchedDownCameraMeasuresItsForwardSpeed) {
  expect_floor_speed(driving(0.9, -15.0, 0.8, 36));
}

TEST(OpticalFlowFloorSpeed, SlowerAndLowerCameraMeasuresItsForwardSpeed) {
  expect_floor_speed(driving(0.4, 0.0, 0.4, 36));
}

TEST(OpticalFlowFloorSpeed, StandingStillIsNotApproachingAndHasNoDistance) {
  const Drive drive = driving(0.6, 0.0, 0.0, 36);
  const std::vector<FlowStep> steps = settled_run(drive, context_of(drive, true));
  ASSERT_FALSE(steps.empty());
  for (const FlowStep& step : steps) {
    EXPECT_NEAR(step.value("floor_speed_mps"), 0.0, 0.05) << "frame " << step.frame;
    EXPECT_EQ(step.result.has_distance, 0) << "frame " << step.frame;
    EXPECT_EQ(step.result.obstacle, 0) << "frame " << step.frame;
  }
}

TEST(OpticalFlowFloorSpeed, ApproachedBoxGetsADistanceAndIsAnObstacleWhenNear) {
  constexpr double kDangerM = 1.5;
  for (const double pitch : {0.0, -15.0}) {
    const Drive drive{
        .height_m = 0.5, .pitch_deg = pitch, .speed_mps = 1.0, .frames = 60, .box_start_m = 3.2};
    const std::vector<FlowStep> steps = settled_run(drive, context_of(drive, true, kDangerM));
    ASSERT_FALSE(steps.empty());
    for (const FlowStep& step : steps) {
      const double truth = box_distance_at(drive, time_of(step));
      std::printf(
          "pitch %.0f frame %zu: box %.2f m, distance %.2f m, TTC %.2f s, floor speed "
          "%.2f m/s, obstacle %d, confidence %.2f\n",
          pitch, step.frame, truth, step.result.has_distance ? step.result.distance_m : -1.0,
          step.result.ttc_s, step.value("floor_speed_mps"), step.result.obstacle,
          step.result.confidence);
      ASSERT_EQ(step.result.has_distance, 1) << "pitch " << pitch << " frame " << step.frame;
      EXPECT_NEAR(step.result.distance_m, truth, 0.15 * truth)
          << "pitch " << pitch << " frame " << step.frame;
      // Clear of the threshold by the tolerance, the answer must be right.
      if (truth < 0.85 * kDangerM) {
        EXPECT_EQ(step.result.obstacle, 1) << step.frame;
      }
      if (truth > 1.15 * kDangerM) {
        EXPECT_EQ(step.result.obstacle, 0) << step.frame;
      }
    }
  }
}

TEST(OpticalFlowFloorSpeed, WithoutACameraThereIsNoFloorSpeedAndNoDistance) {
  const Drive drive = driving(0.5, 0.0, 1.0, 40, 3.2);
  const std::vector<FlowStep> steps = settled_run(drive, context_of(drive, false, 1.5));
  ASSERT_FALSE(steps.empty());
  for (const FlowStep& step : steps) {
    EXPECT_FALSE(monocle::test::find_value(step.result, "floor_speed_mps").has_value());
    EXPECT_EQ(step.result.has_distance, 0) << "frame " << step.frame;
    EXPECT_EQ(step.result.obstacle, 0) << "no distance, no TTC rule; frame " << step.frame;
  }
}

}  // namespace
