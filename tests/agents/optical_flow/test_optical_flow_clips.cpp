// The optical_flow agent on the shared real clips. Prints its per-frame
// figures (docs/agents-optical-flow.md quotes them):
//   build/bin/test_optical_flow_clips
#include "clip_reader.hpp"
#include "flow_harness.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace monocle::test {
namespace {

void print_steps(const char* clip, const std::vector<FlowStep>& steps) {
  std::printf(
      "%s: frame  ttc_est  ttc_true  obstacle  confidence  scene_conf  tracked  inliers  "
      "scale\n",
      clip);
  for (const FlowStep& step : steps) {
    std::printf("%s: %5zu  %7.2f  %8.2f  %8d  %10.2f  %10.2f  %7.0f  %7.0f  %.5f\n", clip,
                step.frame, step.result.has_ttc != 0 ? step.result.ttc_s : std::nan(""),
                step.true_ttc_s, step.result.obstacle, static_cast<double>(step.result.confidence),
                static_cast<double>(step.scene_confidence), step.value("tracked"),
                step.value("inliers"), step.value("scale"));
  }
}

// Spearman rank correlation of two equally long series (no ties expected).
double rank_correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const auto ranks_of = [](const std::vector<double>& values) {
    std::vector<std::size_t> order(values.size());
    std::iota(order.begin(), order.end(), 0U);
    std::sort(order.begin(), order.end(),
              [&](std::size_t x, std::size_t y) { return values[x] < values[y]; });
    std::vector<double> ranks(values.size());
    for (std::size_t r = 0; r < order.size(); ++r) ranks[order[r]] = static_cast<double>(r);
    return ranks;
  };
  const std::vector<double> ra = ranks_of(a);
  const std::vector<double> rb = ranks_of(b);
  double sum_d2 = 0.0;
  for (std::size_t i = 0; i < ra.size(); ++i) sum_d2 += (ra[i] - rb[i]) * (ra[i] - rb[i]);
  const auto n = static_cast<double>(ra.size());
  return 1.0 - 6.0 * sum_d2 / (n * (n * n - 1.0));
}

double rank_correlation_with_index(const std::vector<double>& values) {
  std::vector<double> index(values.size());
  std::iota(index.begin(), index.end(), 0.0);
  return rank_correlation(values, index);
}

TEST(OpticalFlowClips, CastleSimuApproachThenOrbit) {
  const auto clip = shared_clip("castle_simu");
  if (!std::filesystem::exists(clip / "frames")) GTEST_SKIP() << "no shared clip " << clip;
  const auto frames = read_clip(clip, 10.0);  // nominal 10 fps, no timestamps shipped
  ASSERT_EQ(frames.size(), 40U);
  const auto steps = run_flow(frames);
  print_steps("castle_simu", steps);

  // Approach (frames 2-26; 27 is the stop). The true TTC falls to its
  // minimum at frame 14 as the camera slows, then rises: the estimate must
  // fall over 2-14 and follow the truth's ups and downs over 2-25 (on 26 the
  // camera all but stops, truth 19 s; 'not approaching' is fair there).
  std::vector<double> estimated;
  std::vector<double> truth;
  double relative_error_sum = 0.0;
  double confidence_sum = 0.0;
  for (std::size_t k = 2; k <= 25; ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const monocle_result& result = steps[k].result;
    ASSERT_NE(result.has_ttc, 0);
    ASSERT_TRUE(std::isfinite(result.ttc_s));
    EXPECT_EQ(result.obstacle, 0);  // the truth never drops under the 2 s threshold
    estimated.push_back(result.ttc_s);
    truth.push_back(steps[k].true_ttc_s);
    relative_error_sum += std::abs(result.ttc_s - steps[k].true_ttc_s) / steps[k].true_ttc_s;
    confidence_sum += static_cast<double>(result.confidence);
  }
  const std::vector<double> falling(estimated.begin(), estimated.begin() + 13);  // frames 2-14
  const double rho_falling = rank_correlation_with_index(falling);
  const double rho_truth = rank_correlation(estimated, truth);
  std::vector<double> ratios;
  for (std::size_t i = 0; i < estimated.size(); ++i) ratios.push_back(estimated[i] / truth[i]);
  std::sort(ratios.begin(), ratios.end());
  const double median_ratio = ratios[ratios.size() / 2];
  const double mean_error = relative_error_sum / static_cast<double>(estimated.size());
  const double mean_confidence = confidence_sum / static_cast<double>(estimated.size());
  std::printf(
      "castle_simu: frames 2-14 rank correlation of TTC with frame %.2f; frames 2-25 "
      "rank correlation with truth %.2f, median est/true %.2f, mean |relative error| "
      "%.0f %%, mean confidence %.2f\n",
      rho_falling, rho_truth, median_ratio, 100.0 * mean_error, mean_confidence);
  EXPECT_LT(rho_falling, -0.8);
  EXPECT_GT(rho_truth, 0.6);  // 0.69: frames 14-25 read the nearest structure (see the doc)
  EXPECT_GT(median_ratio, 0.5);
  EXPECT_LT(median_ratio, 2.0);
  EXPECT_LT(mean_error, 0.5);
  EXPECT_GT(mean_confidence, 0.4);

  // Frames 28-39: the camera keeps moving (orbiting, the image changes most
  // here) but the central depth stays put: no obstacle, no near contact.
  int infinite = 0;
  for (std::size_t k = 29; k < steps.size(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    EXPECT_EQ(steps[k].result.obstacle, 0);
    if (steps[k].result.has_ttc == 0) {  // no estimate: it must not pretend
      EXPECT_LE(steps[k].result.confidence, 0.02F);
      continue;
    }
    EXPECT_GT(steps[k].result.ttc_s, 5.0 * 2.0);
    infinite += std::isinf(steps[k].result.ttc_s) ? 1 : 0;
  }
  std::printf("castle_simu: frames 29-39 %d of 11 with infinite TTC\n", infinite);
  EXPECT_GE(infinite, 8);
}

TEST(OpticalFlowClips, VispCubeFloorRunsAndTracks) {
  const auto clip = shared_clip("visp_cube_floor");
  if (!std::filesystem::exists(clip / "frames")) GTEST_SKIP() << "no shared clip " << clip;
  const auto frames = read_clip(clip, 25.0);
  ASSERT_EQ(frames.size(), 80U);
  const auto steps = run_flow(frames);
  print_steps("visp_cube_floor", steps);
  const auto estimates = estimates_of(steps);
  ASSERT_EQ(estimates.size(), 79U);
  // A heavily textured poster: the scene must read as suited to flow.
  for (const FlowStep& step : estimates) EXPECT_GE(step.scene_confidence, 0.7F);
}

}  // namespace
}  // namespace monocle::test
