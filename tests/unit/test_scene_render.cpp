// The synthetic suite's ground truth agrees with its geometry, and the
// renderer is deterministic for a seed.
#include <monocle/scenegen/scenarios.hpp>
#include <monocle/scenegen/sequence.hpp>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace {

using namespace monocle::scene;

const Scenario& find(const std::vector<Scenario>& suite, const std::string& name) {
  const auto it =
      std::find_if(suite.begin(), suite.end(), [&](const Scenario& s) { return s.name == name; });
  EXPECT_NE(it, suite.end()) << name;
  return *it;
}

TEST(SceneRender, PlainWallDistanceShrinksAtTheWalkingSpeed) {
  const auto suite = standard_scenarios(1);
  const Scenario& wall = find(suite, "plain_wall_approach");
  // Speed from the path: 3.6 m in 6 s.
  const double speed = 0.6;
  std::optional<double> previous;
  int obstacle_frames = 0;
  for (int frame = 0; frame < wall.frames; frame += 5) {
    const double t = frame / wall.fps;
    const FrameTruth truth =
        truth_of(wall, render(wall.scene, wall.camera, pose_at(wall.path, t)), t);
    ASSERT_TRUE(truth.distance_m.has_value());
    EXPECT_NEAR(*truth.distance_m, 4.0 - speed * t, 1e-3) << "frame " << frame;
    EXPECT_NEAR(*truth.ttc_s, *truth.distance_m / speed, 1e-3);
    if (previous) {
      EXPECT_LT(*truth.distance_m, *previous);
    }
    previous = truth.distance_m;
    // The wall fills the central region: obstacle exactly when nearer than the danger distance.
    EXPECT_EQ(truth.obstacle, *truth.distance_m < wall.rule.danger_distance_m) << "frame " << frame;
    obstacle_frames += truth.obstacle ? 1 : 0;
  }
  EXPECT_GT(obstacle_frames, 0);
}

TEST(SceneRender, NegativeScenariosHaveNoObstacleFrames) {
  const auto suite = standard_scenarios(3);
  for (const char* name : {"plain_floor_from_above", "free_corridor", "sideways_pan"}) {
    const Scenario& s = find(suite, name);
    for (int frame = 0; frame < s.frames; frame += 9) {
      const RenderedFrame rendered = render_frame(s, frame, 3);
      EXPECT_FALSE(rendered.truth.obstacle) << name << " frame " << frame;
    }
  }
  // Floor only: nothing that is not floor in the central region at all.
  const Scenario& floor = find(suite, "plain_floor_from_above");
  EXPECT_FALSE(render_frame(floor, 40, 3).truth.distance_m.has_value());
  EXPECT_FLOAT_EQ(static_cast<float>(render_frame(floor, 40, 3).truth.pitch_deg), -60.0F);
  // A sideways slide never closes in: TTC is infinite.
  const Scenario& pan = find(suite, "sideways_pan");
  EXPECT_TRUE(std::isinf(*render_frame(pan, 30, 3).truth.ttc_s));
}

TEST(SceneRender, FloorObjectBecomesAnObstacleAsTheCameraPassesOverIt) {
  const auto suite = standard_scenarios(1);
  const Scenario& s = find(suite, "floor_object_from_above");
  EXPECT_FALSE(render_frame(s, 0, 1).truth.obstacle);  // box not yet in the central region
  bool seen = false;
  for (int frame = 0; frame < s.frames; frame += 3)
    seen |= render_frame(s, frame, 1).truth.obstacle;
  EXPECT_TRUE(seen);
}

TEST(SceneRender, DeterministicForASeed) {
  const Scenario a = find(standard_scenarios(7), "mixed_tour");
  const Scenario b = find(standard_scenarios(7), "mixed_tour");
  const Scenario c = find(standard_scenarios(8), "mixed_tour");
  const RenderedFrame first = render_frame(a, 20, 7);
  const RenderedFrame again = render_frame(b, 20, 7);
  const RenderedFrame other = render_frame(c, 20, 8);
  EXPECT_EQ(cv::norm(first.image, again.image, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(first.image, other.image, cv::NORM_L1), 0.0);
  EXPECT_EQ(format_label_row(20, first.truth), format_label_row(20, again.truth));
}

TEST(SceneRender, ColourfulBoxIsFarMoreVariedThanThePlainWall) {
  const auto suite = standard_scenarios(1);
  const auto spread = [](const Scenario& s, int frame) {
    cv::Mat gray;
    cv::cvtColor(render_frame(s, frame, 1).image, gray, cv::COLOR_BGR2GRAY);
    const cv::Rect central(gray.cols / 4, gray.rows / 4, gray.cols / 2, gray.rows / 2);
    cv::Scalar mean;
    cv::Scalar deviation;
    cv::meanStdDev(gray(central), mean, deviation);
    return deviation[0];
  };
  EXPECT_LT(spread(find(suite, "plain_wall_approach"), 80), 6.0);  // noise only
  EXPECT_GT(spread(find(suite, "colourful_obstacle_approach"), 80), 25.0);
}

}  // namespace
