// With nothing to compare yet (the first frame, the first after a long gap)
// or too few agreeing points, optical_flow has no estimate: confidence ~0, so
// it never wins a decision by default, and no TTC.
#include "flow_harness.hpp"

#include <gtest/gtest.h>

namespace monocle::test {
namespace {

constexpr float kNoEstimate = 0.02F;

TEST(OpticalFlowUnknownStart, FirstFrameHasNoEstimateAndNoConfidence) {
  for (const char* method : {"per_object", "robust_fit", "per_vector_centre"}) {
    SCOPED_TRACE(method);
    const auto steps = run_flow(approach_sequence({}), FlowParams({}, {{"ttc_method", method}}));
    ASSERT_TRUE(steps.front().processed);
    const monocle_result& first = steps.front().result;
    EXPECT_LE(first.confidence, kNoEstimate);
    EXPECT_EQ(first.has_ttc, 0);
    EXPECT_EQ(first.obstacle, 0);
    // The next frame has one, and is sure of it in a textured scene.
    EXPECT_NE(steps[1].result.has_ttc, 0);
    EXPECT_GT(steps[1].result.confidence, 0.5F);
  }
}

TEST(OpticalFlowUnknownStart, FirstFrameAfterALongGapHasNoEstimate) {
  auto frames = approach_sequence({});
  for (std::size_t k = 30; k < frames.size(); ++k) frames[k].timestamp_s += 5.0;
  const auto steps = run_flow(frames);
  EXPECT_LE(steps[30].result.confidence, kNoEstimate);
  EXPECT_EQ(steps[30].result.has_ttc, 0);
}

TEST(OpticalFlowUnknownStart, PlainWallGivesNoEstimate) {
  const auto steps = run_flow(plain_wall_sequence({320, 240}, 20, 30.0, 2.0, 7));
  for (const FlowStep& step : steps) {
    SCOPED_TRACE("frame " + std::to_string(step.frame));
    EXPECT_LE(step.result.confidence, kNoEstimate);
    EXPECT_EQ(step.result.obstacle, 0);
  }
}

// "Not approaching" is an estimate (of clear), not an unknown: a still
// textured view answers with a TTC of infinity and the confidence of its
// tracking.
TEST(OpticalFlowUnknownStart, StillTexturedViewIsAnEstimateOfNotApproaching) {
  const auto estimates = estimates_of(run_flow(pan_sequence({320, 240}, 20, 30.0, 0.0, 5)));
  ASSERT_FALSE(estimates.empty());
  for (const FlowStep& step : estimates) {
    SCOPED_TRACE("frame " + std::to_string(step.frame));
    ASSERT_NE(step.result.has_ttc, 0);
    EXPECT_FALSE(std::isfinite(step.result.ttc_s));
    EXPECT_EQ(step.result.obstacle, 0);
    EXPECT_GT(step.result.confidence, 0.5F);
  }
}

}  // namespace
}  // namespace monocle::test
