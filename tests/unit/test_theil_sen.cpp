// The Theil-Sen line the agents' distance tracks share
// (plugins/common/theil_sen.hpp): median pairwise slope, median offset; and
// the median it rests on (median.hpp).
#include <monocle/plugins/common/median.hpp>
#include <monocle/plugins/common/theil_sen.hpp>

#include <gtest/gtest.h>

#include <optional>
#include <utility>
#include <vector>

namespace {

using monocle::plugins::common::median_of;
using monocle::plugins::common::theil_sen_slope;
using monocle::plugins::common::theil_sen_value_at;
using Samples = std::vector<std::pair<double, double>>;  // time, value

double time_of(const std::pair<double, double>& sample) {
  return sample.first;
}
double value_of(const std::pair<double, double>& sample) {
  return sample.second;
}

TEST(TheilSen, MedianTakesTheUpperOfAnEvenCount) {
  std::vector<double> odd{3.0, 1.0, 2.0};
  EXPECT_DOUBLE_EQ(median_of(odd), 2.0);
  std::vector<double> even{4.0, 1.0, 3.0, 2.0};
  EXPECT_DOUBLE_EQ(median_of(even), 3.0);
}

TEST(TheilSen, AStraightLineIsItself) {
  Samples samples;
  for (int i = 0; i < 8; ++i) samples.emplace_back(0.1 * i, 5.0 - (0.2 * i));
  std::vector<double> scratch;
  const std::optional<double> slope = theil_sen_slope(samples, time_of, value_of, scratch);
  ASSERT_TRUE(slope.has_value());
  EXPECT_NEAR(*slope, -2.0, 1e-9);
  EXPECT_NEAR(theil_sen_value_at(samples, *slope, 0.7, time_of, value_of, scratch), 3.6, 1e-9);
  EXPECT_NEAR(theil_sen_value_at(samples, *slope, 1.0, time_of, value_of, scratch), 3.0, 1e-9);
}

// Two of ten samples wildly off: a least-squares line through these has a
// slope of -0.28 instead of -1; the median slope and offset keep to the other
// eight.
TEST(TheilSen, AFewWildSamplesDoNotTiltIt) {
  Samples samples;
  for (int i = 0; i < 10; ++i) samples.emplace_back(static_cast<double>(i), 10.0 - i);
  samples[1].second = 30.0;
  samples[8].second = 40.0;
  std::vector<double> scratch;
  const std::optional<double> slope = theil_sen_slope(samples, time_of, value_of, scratch);
  ASSERT_TRUE(slope.has_value());
  EXPECT_NEAR(*slope, -1.0, 1e-9);
  EXPECT_NEAR(theil_sen_value_at(samples, *slope, 9.0, time_of, value_of, scratch), 1.0, 1e-9);
}

TEST(TheilSen, NoSlopeWithoutTwoDistinctTimes) {
  std::vector<double> scratch;
  EXPECT_FALSE(theil_sen_slope(Samples{}, time_of, value_of, scratch).has_value());
  EXPECT_FALSE(theil_sen_slope(Samples{{1.0, 2.0}}, time_of, value_of, scratch).has_value());
  EXPECT_FALSE(
      theil_sen_slope(Samples{{1.0, 2.0}, {1.0, 5.0}}, time_of, value_of, scratch).has_value());
}

TEST(TheilSen, TheScratchIsReusedNotGrown) {
  Samples samples;
  for (int i = 0; i < 12; ++i) samples.emplace_back(0.05 * i, 2.0 + (0.1 * i));
  std::vector<double> scratch;
  (void)theil_sen_slope(samples, time_of, value_of, scratch);
  const std::size_t capacity = scratch.capacity();
  EXPECT_GE(capacity, 66U);  // 12 samples, 66 pairs
  for (int run = 0; run < 5; ++run) (void)theil_sen_slope(samples, time_of, value_of, scratch);
  EXPECT_EQ(scratch.capacity(), capacity);
}

}  // namespace
