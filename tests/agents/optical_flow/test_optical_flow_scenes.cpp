// The optical_flow agent on synthetic sequences with known motion.
#include "flow_harness.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace monocle::test {
namespace {

constexpr double kThresholdS = 2.0;  // danger.ttc_s of a frame without a danger rule
constexpr double kTtcTolerance = 0.15;

double relative_error(double estimate, double truth) {
  return std::abs(estimate - truth) / truth;
}

// Every estimate: confident, TTC within tolerance, obstacle iff TTC is clearly
// under the threshold. Returns the worst relative TTC error.
double expect_tracks_approach(const std::vector<FlowStep>& estimates) {
  double worst = 0.0;
  EXPECT_GE(estimates.size(), 10U);
  for (const FlowStep& step : estimates) {
    SCOPED_TRACE("frame " + std::to_string(step.frame));
    EXPECT_GE(step.result.confidence, 0.7F);
    EXPECT_GE(step.scene_confidence, 0.7F);
    EXPECT_NE(step.result.has_ttc, 0);
    const double error = relative_error(step.result.ttc_s, step.true_ttc_s);
    EXPECT_LT(error, kTtcTolerance) << "ttc " << step.result.ttc_s << " truth " << step.true_ttc_s;
    worst = std::max(worst, error);
    if (step.true_ttc_s < kThresholdS * (1.0 - kTtcTolerance)) {
      EXPECT_NE(step.result.obstacle, 0);
    }
    if (step.true_ttc_s > kThresholdS * (1.0 + kTtcTolerance)) {
      EXPECT_EQ(step.result.obstacle, 0);
    }
  }
  return worst;
}

TEST(OpticalFlowScenes, PlainWallIsNotConfidentAndRaisesNoConfidentObstacle) {
  const auto steps = run_flow(plain_wall_sequence({320, 240}, 30, 30.0, 2.0, 7));
  for (const FlowStep& step : steps) {
    SCOPED_TRACE("frame " + std::to_string(step.frame));
    EXPECT_LT(step.scene_confidence, 0.3F);
    if (!step.processed) continue;
    EXPECT_LT(step.result.confidence, 0.3F);
    EXPECT_FALSE(step.result.obstacle != 0 && step.result.confidence >= 0.5F);
  }
}

TEST(OpticalFlowScenes, CentredApproachGivesTtcWithinFifteenPercent) {
  const auto estimates = estimates_of(run_flow(approach_sequence({})));
  const double worst = expect_tracks_approach(estimates);
  std::printf("centred approach: worst TTC error %.1f %%\n", 100.0 * worst);
  // The FOE found is the image centre.
  for (const FlowStep& step : estimates) {
    EXPECT_NEAR(step.value("foe_x"), 160.0, 8.0);
    EXPECT_NEAR(step.value("foe_y"), 120.0, 8.0);
  }
}

TEST(OpticalFlowScenes, OffCentreApproachFindsTheFocusOfExpansion) {
  ApproachSpec spec;
  spec.foe_offset_px = {60.0, 0.0};
  spec.seed = 3;
  const auto estimates = estimates_of(run_flow(approach_sequence(spec)));
  const double worst = expect_tracks_approach(estimates);
  std::printf("approach, FOE 60 px off centre: worst TTC error %.1f %%\n", 100.0 * worst);
  for (const FlowStep& step : estimates) {
    SCOPED_TRACE("frame " + std::to_string(step.frame));
    EXPECT_NEAR(step.value("foe_x"), 220.0, 8.0);
    EXPECT_NEAR(step.value("foe_y"), 120.0, 8.0);
    // The region reported is around the focus of expansion.
    ASSERT_NE(step.result.has_region, 0);
    const monocle_rect& region = step.result.region;
    EXPECT_TRUE(region.x <= 220 && 220 <= region.x + region.width);
    EXPECT_TRUE(region.y <= 120 && 120 <= region.y + region.height);
  }
}

TEST(OpticalFlowScenes, ApproachAtFullResolution) {
  ApproachSpec spec;
  spec.frame_size = {640, 480};
  spec.frames = 45;
  spec.seed = 5;
  const double worst = expect_tracks_approach(estimates_of(run_flow(approach_sequence(spec))));
  std::printf("640x480 approach: worst TTC error %.1f %%\n", 100.0 * worst);
}

TEST(OpticalFlowScenes, ProcessingEveryThirdFrameKeepsTtcWithinFifteenPercent) {
  const auto steps = run_flow(approach_sequence({}), FlowParams{}, 3);
  const auto estimates = estimates_of(steps);
  const double worst = expect_tracks_approach(estimates);
  std::printf("approach processed every 3rd frame: worst TTC error %.1f %%\n", 100.0 * worst);
  for (const FlowStep& step : estimates) EXPECT_NEAR(step.value("dt_s"), 0.1, 1e-9);
}

TEST(OpticalFlowScenes, SidewaysPanIsNoObstacleForTheRobustFit) {
  const auto estimates = estimates_of(run_flow(pan_sequence({320, 240}, 40, 30.0, 4.0, 11)));
  ASSERT_GE(estimates.size(), 30U);
  for (const FlowStep& step : estimates) {
    SCOPED_TRACE("frame " + std::to_string(step.frame));
    EXPECT_EQ(step.result.obstacle, 0);
    EXPECT_GE(step.result.confidence, 0.7F);  // sure that nothing is coming
    ASSERT_NE(step.result.has_ttc, 0);
    EXPECT_GT(step.result.ttc_s, 10.0 * kThresholdS);
  }
}

// Documents the paper's method: with the image centre taken as the focus of
// expansion, a pan's vectors on the leading side read as expansion, and
// enough of them fall under the threshold to raise false obstacles.
TEST(OpticalFlowScenes, SidewaysPanFoolsThePapersPerVectorCentreMethod) {
  const FlowParams paper_mode({}, {{"ttc_method", "per_vector_centre"}});
  const auto estimates =
      estimates_of(run_flow(pan_sequence({320, 240}, 40, 30.0, 4.0, 11), paper_mode));
  ASSERT_GE(estimates.size(), 30U);
  std::size_t false_obstacles = 0;
  double share_sum = 0.0;
  for (const FlowStep& step : estimates) {
    false_obstacles += step.result.obstacle != 0 ? 1U : 0U;
    share_sum += step.value("vector_share_below");
  }
  const double mean_share = share_sum / static_cast<double>(estimates.size());
  std::printf(
      "pan, per_vector_centre: %zu of %zu frames false obstacles, mean %.0f %% of "
      "vectors under %.1f s\n",
      false_obstacles, estimates.size(), 100.0 * mean_share, kThresholdS);
  EXPECT_GT(mean_share, 0.3);
  EXPECT_GT(false_obstacles, estimates.size() / 2);
}

TEST(OpticalFlowScenes, PapersPerVectorCentreMethodIsRightForACentredApproach) {
  const FlowParams paper_mode({}, {{"ttc_method", "per_vector_centre"}});
  const auto estimates = estimates_of(run_flow(approach_sequence({}), paper_mode));
  ASSERT_GE(estimates.size(), 30U);
  for (const FlowStep& step : estimates) {
    SCOPED_TRACE("frame " + std::to_string(step.frame));
    ASSERT_NE(step.result.has_ttc, 0);
    EXPECT_LT(relative_error(step.result.ttc_s, step.true_ttc_s), kTtcTolerance);
  }
}

TEST(OpticalFlowScenes, InPlaneRotationIsNoObstacle) {
  const auto estimates = estimates_of(run_flow(rotation_sequence({320, 240}, 40, 30.0, 1.5, 13)));
  ASSERT_GE(estimates.size(), 30U);
  for (const FlowStep& step : estimates) {
    SCOPED_TRACE("frame " + std::to_string(step.frame));
    EXPECT_EQ(step.result.obstacle, 0);
    // getRotationMatrix2D turns counter-clockwise on screen; the agent reports
    // angles in image axes (y down), where that is negative.
    EXPECT_NEAR(step.value("rotation_deg_per_s"), -1.5 * 30.0, 3.0);  // 1.5° per frame at 30 fps
    ASSERT_NE(step.result.has_ttc, 0);
    EXPECT_GT(step.result.ttc_s, 10.0 * kThresholdS);
  }
}

TEST(OpticalFlowScenes, LongGapRestartsTrackingInsteadOfMatchingAcrossIt) {
  // Two halves of an approach 5 s apart (beyond max_gap_s = 1 s): the first
  // frame after the gap only re-establishes tracking.
  auto frames = approach_sequence({});
  for (std::size_t k = 30; k < frames.size(); ++k) frames[k].timestamp_s += 5.0;
  const auto steps = run_flow(frames);
  EXPECT_EQ(steps[30].result.has_ttc, 0);
  EXPECT_EQ(steps[30].result.obstacle, 0);
  EXPECT_NE(steps[31].result.has_ttc, 0);
}

}  // namespace
}  // namespace monocle::test
