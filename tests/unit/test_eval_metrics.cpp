// The evaluation's arithmetic: confusion counts, ratios, the paper's
// per-scenario success, TTC error and the improvement formula.
#include <monocle/eval/metrics.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using monocle::FrameLabel;
using monocle::FrameOutcome;
using monocle::score_clip;

std::vector<FrameLabel> labels_of(const std::vector<int>& values) {
  std::vector<FrameLabel> labels;
  for (const int v : values) {
    FrameLabel label;
    if (v >= 0) label.obstacle = v == 1;
    labels.push_back(label);
  }
  return labels;
}

FrameOutcome outcome(bool known, bool obstacle, std::optional<double> ttc_s = std::nullopt,
                     std::optional<double> distance_m = std::nullopt) {
  FrameOutcome result;
  result.known = known;
  result.obstacle = obstacle;
  result.ttc_s = ttc_s;
  result.distance_m = distance_m;
  return result;
}

std::vector<FrameOutcome> outcomes_of(const std::vector<bool>& values) {
  std::vector<FrameOutcome> outcomes;
  outcomes.reserve(values.size());
  for (const bool v : values) outcomes.push_back(outcome(true, v));
  return outcomes;
}

TEST(EvalMetrics, CountsAndRatios) {
  // truth 1 1 1 1 0 0 0 0 -, answers 1 1 1 0 1 0 0 0 1
  const auto m =
      score_clip(labels_of({1, 1, 1, 1, 0, 0, 0, 0, -1}),
                 outcomes_of({true, true, true, false, true, false, false, false, true}));
  EXPECT_EQ(m.true_positives, 3U);
  EXPECT_EQ(m.false_negatives, 1U);
  EXPECT_EQ(m.false_positives, 1U);
  EXPECT_EQ(m.true_negatives, 3U);
  EXPECT_EQ(m.unlabelled, 1U);
  EXPECT_DOUBLE_EQ(*m.precision, 0.75);
  EXPECT_DOUBLE_EQ(*m.recall, 0.75);
  EXPECT_DOUBLE_EQ(*m.f1, 0.75);
  EXPECT_DOUBLE_EQ(*m.false_alarm_rate, 0.25);
  EXPECT_FALSE(*m.detected);  // 0.25 false alarms > 0.2
}

TEST(EvalMetrics, DetectedNeedsHalfThePositivesAndFewFalseAlarms) {
  EXPECT_TRUE(*score_clip(labels_of({1, 1, 0, 0, 0, 0, 0}),
                          outcomes_of({true, false, false, false, false, false, true}))
                   .detected);  // recall 0.5, false alarms 0.2
  EXPECT_FALSE(
      *score_clip(labels_of({1, 1, 1, 0}), outcomes_of({true, false, false, false})).detected);
}

TEST(EvalMetrics, AllNegativeClipIsDetectedWhenQuiet) {
  const auto quiet =
      score_clip(labels_of({0, 0, 0, 0, 0}), outcomes_of({false, false, false, false, true}));
  EXPECT_TRUE(*quiet.detected);
  EXPECT_FALSE(quiet.recall.has_value());
  EXPECT_FALSE(quiet.f1.has_value());
  const auto noisy =
      score_clip(labels_of({0, 0, 0, 0, 0}), outcomes_of({false, false, false, true, true}));
  EXPECT_FALSE(*noisy.detected);
  EXPECT_DOUBLE_EQ(*noisy.precision, 0.0);
}

TEST(EvalMetrics, UnlabelledClipHasNoVerdict) {
  const auto m = score_clip(labels_of({-1, -1}), outcomes_of({true, false}));
  EXPECT_FALSE(m.detected.has_value());
  EXPECT_EQ(m.unlabelled, 2U);
  // Frames past the end of the labels are unlabelled too.
  EXPECT_EQ(score_clip({}, outcomes_of({true})).unlabelled, 1U);
}

TEST(EvalMetrics, NothingReportedOnPositivesIsF1Zero) {
  const auto m = score_clip(labels_of({1, 1}), outcomes_of({false, false}));
  EXPECT_FALSE(m.precision.has_value());
  EXPECT_DOUBLE_EQ(*m.recall, 0.0);
  EXPECT_DOUBLE_EQ(*m.f1, 0.0);
}

TEST(EvalMetrics, TtcErrorIsTheMedianRelativeErrorOnFiniteLabels) {
  std::vector<FrameLabel> labels(4);
  labels[0].ttc_s = 2.0;
  labels[1].ttc_s = 4.0;
  labels[2].ttc_s = std::numeric_limits<double>::infinity();  // not approaching: not scored
  labels[3].ttc_s = 1.0;
  const std::vector<FrameOutcome> outcomes{outcome(true, true, 3.0), outcome(true, true, 4.4),
                                           outcome(true, true, 5.0), outcome(true, true, 1.2)};
  const auto m = score_clip(labels, outcomes);
  EXPECT_EQ(m.ttc_frames, 3U);
  EXPECT_NEAR(*m.ttc_median_relative_error, 0.2, 1e-12);  // median of 0.5, 0.1, 0.2
}

TEST(EvalMetrics, DistanceErrorIsTheMedianOverFramesWhereBothAreKnown) {
  std::vector<FrameLabel> labels(4);
  labels[0].distance_m = 2.0;
  labels[1].distance_m = 4.0;
  labels[2].distance_m = std::numeric_limits<double>::infinity();  // nothing ahead: not scored
  labels[3].distance_m = 1.0;
  const std::vector<FrameOutcome> outcomes{
      outcome(true, false, std::nullopt, 2.5), outcome(true, false, std::nullopt, 3.0),
      outcome(true, false, std::nullopt, 1.0),
      outcome(true, false)};  // no distance decided: not scored
  const auto m = score_clip(labels, outcomes);
  EXPECT_EQ(m.distance_frames, 2U);
  EXPECT_NEAR(*m.distance_median_abs_error_m, 0.75, 1e-12);     // median of 0.5, 1.0
  EXPECT_NEAR(*m.distance_median_relative_error, 0.25, 1e-12);  // median of 0.25, 0.25
}

TEST(EvalMetrics, UnknownDecisionsCountAsClearAndTheirShareIsReported) {
  const auto labels = labels_of({1, 1, 0, 0});
  const std::vector<FrameOutcome> outcomes{
      outcome(false, false),                       // unknown on an obstacle frame: missed
      outcome(true, true), outcome(false, false),  // unknown on a clear frame: right
      outcome(true, false)};
  const auto m = score_clip(labels, outcomes);
  EXPECT_EQ(m.false_negatives, 1U);
  EXPECT_EQ(m.true_negatives, 2U);
  EXPECT_EQ(m.unknown_frames, 2U);
  EXPECT_NEAR(*m.unknown_share, 0.5, 1e-12);
}

TEST(EvalMetrics, PoolingRecomputesRatiosFromTheSummedCounts) {
  const auto first = score_clip(labels_of({1, 1, 0, 0}), outcomes_of({true, true, false, false}));
  const auto second = score_clip(labels_of({1, 0, 0, 0}), outcomes_of({false, true, true, false}));
  const auto pooled = monocle::pool({&first, &second});
  EXPECT_EQ(pooled.true_positives, 2U);
  EXPECT_EQ(pooled.false_negatives, 1U);
  EXPECT_EQ(pooled.false_positives, 2U);
  EXPECT_EQ(pooled.true_negatives, 3U);
  EXPECT_NEAR(*pooled.precision, 0.5, 1e-12);
  EXPECT_NEAR(*pooled.recall, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(*pooled.false_alarm_rate, 0.4, 1e-12);
  EXPECT_FALSE(pooled.detected.has_value());
}

TEST(EvalMetrics, ImprovementIsRelativeToTheBaseline) {
  // The paper's 66.6 %: 5 scenarios against 3.
  EXPECT_NEAR(*monocle::relative_improvement(5, 3), 2.0 / 3.0, 1e-12);
  EXPECT_FALSE(monocle::relative_improvement(2, 0).has_value());
  EXPECT_DOUBLE_EQ(monocle::median({3.0, 1.0, 2.0, 10.0}), 2.5);
}

}  // namespace
