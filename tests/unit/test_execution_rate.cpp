// The execution-rate rule: confidence -> frames between full estimations,
// smoothed so it follows a change within a few frames without flickering.
#include <monocle/schedule/execution_rate.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using monocle::ExecutionRate;
using monocle::period_for_confidence;

// Which of `confidences` (one per frame) made the estimation due; it is
// assumed to run whenever due.
std::vector<bool> runs_for(ExecutionRate& rate, const std::vector<float>& confidences) {
  std::vector<bool> runs;
  for (const float confidence : confidences) {
    const bool due = rate.observe(confidence);
    if (due) rate.ran();
    runs.push_back(due);
  }
  return runs;
}

TEST(ExecutionRate, ConfidenceMapsLinearlyFromMaxToMinPeriod) {
  EXPECT_EQ(period_for_confidence(1.0, 1, 10), 1);
  EXPECT_EQ(period_for_confidence(0.0, 1, 10), 10);
  EXPECT_EQ(period_for_confidence(0.5, 1, 10), 6);  // 5.5 rounds up
  EXPECT_EQ(period_for_confidence(0.5, 2, 4), 3);
  EXPECT_EQ(period_for_confidence(0.9, 5, 5), 5);
}

TEST(ExecutionRate, OutOfRangeConfidenceIsClamped) {
  EXPECT_EQ(period_for_confidence(1.7, 1, 10), 1);
  EXPECT_EQ(period_for_confidence(-0.3, 1, 10), 10);
  EXPECT_EQ(period_for_confidence(std::nan(""), 1, 10), 10);
  // Periods given the wrong way round or below 1 still give a usable period.
  EXPECT_EQ(period_for_confidence(0.0, 0, 0), 1);
  EXPECT_EQ(period_for_confidence(0.0, 8, 3), 3);
}

TEST(ExecutionRate, FirstFrameAlwaysRunsThenEveryPeriodFrames) {
  ExecutionRate unsuited(1, 4);
  const std::vector<bool> runs = runs_for(unsuited, std::vector<float>(9, 0.0F));
  EXPECT_EQ(runs, (std::vector<bool>{true, false, false, false, true, false, false, false, true}));
  EXPECT_EQ(unsuited.period(), 4);

  ExecutionRate confident(1, 4);
  const std::vector<bool> every = runs_for(confident, std::vector<float>(5, 1.0F));
  EXPECT_EQ(every, std::vector<bool>(5, true));
  EXPECT_EQ(confident.period(), 1);
}

TEST(ExecutionRate, NotRunningKeepsItDue) {
  ExecutionRate rate(1, 3);
  ASSERT_TRUE(rate.observe(0.0F));  // first frame; the estimation does not happen (say it failed)
  EXPECT_TRUE(rate.observe(0.0F));  // still no result: still due
  rate.ran();
  EXPECT_FALSE(rate.observe(0.0F));
}

TEST(ExecutionRate, PeriodFollowsAConfidenceDropWithinAFewFrames) {
  ExecutionRate rate(1, 10);
  for (int i = 0; i < 10; ++i) (void)rate.observe(1.0F);
  ASSERT_EQ(rate.period(), 1);
  std::vector<int> periods;
  for (int i = 0; i < 8; ++i) {
    (void)rate.observe(0.0F);
    periods.push_back(rate.period());
  }
  EXPECT_GE(periods[0], 5);   // halfway after one frame
  EXPECT_GE(periods[2], 8);   // nearly there after three
  EXPECT_EQ(periods[7], 10);  // settled
  for (size_t i = 1; i < periods.size(); ++i) EXPECT_GE(periods[i], periods[i - 1]);  // monotone
}

TEST(ExecutionRate, PeriodFollowsAConfidenceRiseWithinAFewFrames) {
  ExecutionRate rate(1, 10);
  for (int i = 0; i < 10; ++i) (void)rate.observe(0.0F);
  ASSERT_EQ(rate.period(), 10);
  std::vector<int> periods;
  for (int i = 0; i < 8; ++i) {
    (void)rate.observe(1.0F);
    periods.push_back(rate.period());
  }
  EXPECT_LE(periods[0], 6);
  EXPECT_LE(periods[2], 2);
  EXPECT_EQ(periods[7], 1);
}

TEST(ExecutionRate, OneOddFrameDoesNotSwingThePeriod) {
  ExecutionRate rate(1, 10);
  for (int i = 0; i < 10; ++i) (void)rate.observe(0.0F);
  (void)rate.observe(1.0F);  // a single confident frame in an unsuited scene
  EXPECT_GE(rate.period(), 5);
}

TEST(ExecutionRate, ConfidenceOnARoundingBoundaryDoesNotFlicker) {
  ExecutionRate rate(1, 10);
  // Ideal periods 5.45 and 5.55 alternate around the 5/6 boundary.
  const auto below = static_cast<float>((10.0 - 5.45) / 9.0);
  const auto above = static_cast<float>((10.0 - 5.55) / 9.0);
  for (int i = 0; i < 10; ++i) (void)rate.observe(i % 2 == 0 ? below : above);
  const int settled = rate.period();
  for (int i = 0; i < 20; ++i) {
    (void)rate.observe(i % 2 == 0 ? below : above);
    EXPECT_EQ(rate.period(), settled) << "frame " << i;
  }
}

TEST(ExecutionRate, LowConfidenceRunsLessOftenThanHighConfidence) {
  ExecutionRate low(1, 10);
  ExecutionRate high(1, 10);
  const std::vector<bool> low_runs = runs_for(low, std::vector<float>(100, 0.1F));
  const std::vector<bool> high_runs = runs_for(high, std::vector<float>(100, 0.9F));
  const auto count = [](const std::vector<bool>& runs) {
    return std::count(runs.begin(), runs.end(), true);
  };
  EXPECT_EQ(count(high_runs), 50);  // round(10 - 0.9 * 9) = 2
  EXPECT_EQ(count(low_runs), 12);   // round(10 - 0.1 * 9) = 9: frames 0, 9, ..., 99
}

}  // namespace
