// track_width_px: tracking on a whole-factor reduction of the frame, with
// every result brought back to frame pixels.
#include "flow_harness.hpp"
#include "tracking_image.hpp"

#include <monocle/plugins/common/floor_geometry.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace monocle::test {
namespace {

using agents::optical_flow::TrackingImage;

TEST(TrackWidth, ZeroTracksTheFramesOwnPixels) {
  TrackingImage tracking(0);
  const cv::Mat gray(720, 1280, CV_8UC1, cv::Scalar(7));
  const cv::Mat& tracked = tracking.update(gray);
  EXPECT_EQ(tracked.data, gray.data);  // no copy
  EXPECT_EQ(tracking.factor(), 1);
  EXPECT_EQ(tracking.to_frame(cv::Point2d(10.0, 20.0)), cv::Point2d(10.0, 20.0));
}

TEST(TrackWidth, TheWholeFactorNearestTheWidthAveragesBlocks) {
  TrackingImage tracking(320);
  cv::Mat gray(720, 1280, CV_8UC1);
  cv::randu(gray, 0, 256);
  const cv::Mat& tracked = tracking.update(gray);
  ASSERT_EQ(tracking.factor(), 4);
  ASSERT_EQ(tracked.size(), cv::Size(320, 180));
  // Pixel (3, 2) is the mean of the frame's 4 x 4 block at (12, 8).
  const double block = cv::mean(gray(cv::Rect(12, 8, 4, 4)))[0];
  EXPECT_NEAR(tracked.at<uchar>(2, 3), block, 0.5 + 1e-9);

  // 856 px (the drone episodes) is nearest 320 at a factor of 3.
  const cv::Mat drone(480, 856, CV_8UC1, cv::Scalar(1));
  EXPECT_EQ(tracking.update(drone).cols, 285);
  EXPECT_EQ(tracking.factor(), 3);
}

TEST(TrackWidth, PointsAndBoxesComeBackInFramePixels) {
  TrackingImage tracking(320);
  const cv::Mat gray(480, 640, CV_8UC1, cv::Scalar(0));
  (void)tracking.update(gray);
  ASSERT_EQ(tracking.factor(), 2);
  // Tracking pixel 0 covers frame pixels 0 and 1: its centre is at 0.5.
  EXPECT_EQ(tracking.to_frame(cv::Point2d(0.0, 0.0)), cv::Point2d(0.5, 0.5));
  EXPECT_EQ(tracking.to_frame(cv::Point2d(159.5, 119.5)), cv::Point2d(319.5, 239.5));
  EXPECT_EQ(tracking.to_frame(cv::Rect(10, 20, 30, 40)), cv::Rect(20, 40, 60, 80));

  // OpenCV rounds 857 / 3 up to 286 columns: a box to the last one stays
  // inside the frame.
  const cv::Mat odd(300, 857, CV_8UC1, cv::Scalar(0));
  ASSERT_EQ(tracking.update(odd).cols, 286);
  const cv::Rect last = tracking.to_frame(cv::Rect(280, 0, 6, 100));
  EXPECT_EQ(last.x + last.width, 857);
}

TEST(TrackWidth, TheCameraInTrackingPixelsSeesTheSameFloor) {
  TrackingImage tracking(320);
  (void)tracking.update(cv::Mat(720, 1280, CV_8UC1, cv::Scalar(0)));
  plugins::common::FloorCamera camera;
  camera.height_m = 0.8;
  camera.fx = 900.0;
  camera.fy = 900.0;
  camera.cx = 639.5;
  camera.cy = 359.5;
  camera.k1 = -0.1;
  camera.pitch_rad = -0.2;
  camera.orientation_known = true;
  const plugins::common::FloorCamera reduced = tracking.in_tracking_pixels(camera);
  for (const cv::Point2d pixel : {cv::Point2d(100.0, 150.0), cv::Point2d(160.0, 170.0)}) {
    const auto in_frame = plugins::common::floor_point_m(camera, tracking.to_frame(pixel));
    const auto in_tracking = plugins::common::floor_point_m(reduced, pixel);
    ASSERT_TRUE(in_frame.has_value());
    ASSERT_TRUE(in_tracking.has_value());
    EXPECT_NEAR(in_tracking->x, in_frame->x, 1e-9);
    EXPECT_NEAR(in_tracking->y, in_frame->y, 1e-9);
  }
}

// The agent tracks a 640x480 approach at 320x240 and reports its focus of
// expansion and region in the frame's pixels, with the TTC it finds at full
// size.
TEST(TrackWidth, AnApproachTrackedAtHalfWidthIsReportedInFramePixels) {
  ApproachSpec spec;
  spec.frame_size = {640, 480};
  spec.frames = 45;
  spec.foe_offset_px = {120.0, 0.0};
  spec.seed = 5;
  const FlowParams half_width({{"track_width_px", 320.0}});
  const auto estimates = estimates_of(run_flow(approach_sequence(spec), half_width));
  ASSERT_GE(estimates.size(), 30U);
  for (const FlowStep& step : estimates) {
    SCOPED_TRACE("frame " + std::to_string(step.frame));
    ASSERT_NE(step.result.has_ttc, 0);
    EXPECT_LT(std::abs(step.result.ttc_s - step.true_ttc_s) / step.true_ttc_s, 0.15);
    EXPECT_NEAR(step.value("foe_x"), 440.0, 12.0);
    EXPECT_NEAR(step.value("foe_y"), 240.0, 12.0);
    ASSERT_NE(step.result.has_region, 0);
    const monocle_rect& region = step.result.region;
    EXPECT_TRUE(region.x <= 440 && 440 <= region.x + region.width);
    EXPECT_TRUE(region.y <= 240 && 240 <= region.y + region.height);
    EXPECT_LE(region.x + region.width, 640);
    EXPECT_LE(region.y + region.height, 480);
  }
}

}  // namespace
}  // namespace monocle::test
