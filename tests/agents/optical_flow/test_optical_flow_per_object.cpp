// Per-object time to contact (ttc_method per_object, the default): of several
// independently expanding regions, the one on the path reached soonest is
// reported, with its region and focus of expansion, and a far background does
// not hide a closing object that covers a small part of a wide frame.
#include "flow_harness.hpp"
#include "object_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace monocle::test {
namespace {

constexpr double kTtcTolerance = 0.10;

double relative_error(double estimate, double truth) {
  return std::abs(estimate - truth) / truth;
}

struct Agreement {
  double worst_ttc_error = 0.0;
  double least_overlap = 1.0;
};

constexpr double kBaselineS = 0.2;  // the declared default baseline_s

// Every estimate over a full baseline names `box`: its TTC within tolerance,
// its region covering most of it and the focus of expansion on it. (Over the
// first few frame intervals an object barely grows apart from its background.)
Agreement expect_reports(const std::vector<FlowStep>& estimates, const ApproachingBox& box,
                         double fps) {
  Agreement agreement;
  std::size_t checked = 0;
  for (const FlowStep& step : estimates) {
    if (step.value("baseline_s") < kBaselineS - 1e-6) continue;
    ++checked;
    SCOPED_TRACE("frame " + std::to_string(step.frame));
    const double t = static_cast<double>(step.frame) / fps;
    EXPECT_NE(step.result.has_ttc, 0);
    const double error = relative_error(step.result.ttc_s, box.ttc_at(t));
    EXPECT_LT(error, kTtcTolerance) << "ttc " << step.result.ttc_s << " truth " << box.ttc_at(t);
    agreement.worst_ttc_error = std::max(agreement.worst_ttc_error, error);
    EXPECT_NE(step.result.has_region, 0);
    const monocle_rect& r = step.result.region;
    const double overlap = overlap_share(cv::Rect(r.x, r.y, r.width, r.height), box.box_at(t));
    EXPECT_GT(overlap, 0.5);
    agreement.least_overlap = std::min(agreement.least_overlap, overlap);
    EXPECT_GT(step.result.confidence, 0.5F);
    EXPECT_NE(step.result.has_foe, 0);
    EXPECT_TRUE(box.box_at(t).contains(
        cv::Point(static_cast<int>(step.result.foe_x), static_cast<int>(step.result.foe_y))))
        << "foe " << step.result.foe_x << ", " << step.result.foe_y;
  }
  EXPECT_GE(checked, 15U);
  return agreement;
}

TEST(OpticalFlowPerObject, OfTwoApproachingBoxesTheSoonerReachedIsReported) {
  ObjectScene scene;
  // Both 3 m away; the left one closes twice as fast (TTC 2 s -> 1.2 s over
  // the clip), the right one at 0.75 m/s (4 s -> 3.2 s).
  scene.boxes.push_back({{180.0, 180.0}, {110.0, 100.0}, 3.0, 1.5, 7, std::nullopt});
  scene.boxes.push_back({{470.0, 180.0}, {110.0, 100.0}, 3.0, 0.75, 8, std::nullopt});
  const auto estimates = estimates_of(run_flow(object_sequence(scene)));
  const Agreement agreement = expect_reports(estimates, scene.boxes[0], scene.fps);
  std::printf("two boxes: worst TTC error %.1f %%, least overlap with the sooner box %.2f\n",
              100.0 * agreement.worst_ttc_error, agreement.least_overlap);
  // Below 2 s (the default danger rule) it is an obstacle.
  EXPECT_NE(estimates.back().result.obstacle, 0);
}

TEST(OpticalFlowPerObject, TheSoonerBoxWinsWhicheverSideItIsOn) {
  ObjectScene scene;
  scene.boxes.push_back({{180.0, 180.0}, {110.0, 100.0}, 3.0, 0.75, 9, std::nullopt});
  scene.boxes.push_back({{470.0, 180.0}, {110.0, 100.0}, 3.0, 1.5, 10, std::nullopt});
  const auto estimates = estimates_of(run_flow(object_sequence(scene)));
  expect_reports(estimates, scene.boxes[1], scene.fps);
}

// A box covering about 4 % of a 1242x375 frame closes in front of a far wall
// that the camera slowly approaches (TTC 20 s): the whole-frame fit follows
// the wall, the per-object method the box.
TEST(OpticalFlowPerObject, ClosingBoxInFrontOfAFarBackgroundOnAWideFrame) {
  ObjectScene scene;
  scene.frame_size = {1242, 375};
  scene.background_ttc_s = 20.0;
  scene.boxes.push_back({{700.0, 200.0}, {150.0, 120.0}, 4.0, 1.6, 11, std::nullopt});
  const auto frames = object_sequence(scene);
  const auto estimates = estimates_of(run_flow(frames));
  const Agreement agreement = expect_reports(estimates, scene.boxes[0], scene.fps);
  std::printf("wide frame, box over a far wall: worst TTC error %.1f %%, least overlap %.2f\n",
              100.0 * agreement.worst_ttc_error, agreement.least_overlap);

  const FlowParams whole_frame({}, {{"ttc_method", "robust_fit"}});
  const auto fitted = estimates_of(run_flow(frames, whole_frame));
  ASSERT_FALSE(fitted.empty());
  std::printf("wide frame, robust_fit: TTC %.1f s against the box's %.1f s\n",
              fitted.back().result.ttc_s,
              scene.boxes[0].ttc_at(static_cast<double>(fitted.back().frame) / scene.fps));
  EXPECT_GT(fitted.back().result.ttc_s,
            2.0 * scene.boxes[0].ttc_at(static_cast<double>(fitted.back().frame) / scene.fps));
}

TEST(OpticalFlowPerObject, ClosingBoxInFrontOfAStaticBackgroundOnAWideFrame) {
  ObjectScene scene;
  scene.frame_size = {1242, 375};
  scene.boxes.push_back({{520.0, 180.0}, {150.0, 120.0}, 4.0, 1.6, 12, std::nullopt});
  expect_reports(estimates_of(run_flow(object_sequence(scene))), scene.boxes[0], scene.fps);
}

// A box that closes beside the path (moving parallel to the camera's axis, so
// its expansion centres on the image centre, off the box) is not in the way:
// nothing on the path is closing.
TEST(OpticalFlowPerObject, ABoxPassingBesideThePathIsNotReported) {
  ObjectScene scene;
  ApproachingBox beside{{140.0, 180.0}, {110.0, 100.0}, 3.0, 1.5, 13, std::nullopt};
  beside.expansion_centre_px = cv::Point2d(320.0, 180.0);  // the image centre
  scene.boxes.push_back(beside);
  const auto frames = object_sequence(scene);
  const auto estimates = estimates_of(run_flow(frames));
  for (const FlowStep& step : estimates) {
    SCOPED_TRACE("frame " + std::to_string(step.frame));
    EXPECT_EQ(step.result.obstacle, 0);
    ASSERT_NE(step.result.has_ttc, 0);
    EXPECT_FALSE(std::isfinite(step.result.ttc_s));
  }
}

}  // namespace
}  // namespace monocle::test
