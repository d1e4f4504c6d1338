// The one-pass cell statistics give what the per-cell OpenCV calls they
// replace gave (cv::mean of the gray cell and of its gradient, GrayEntropy's
// calcHist entropy), on noise, on flat and on structured images, for grids
// that divide the image evenly and grids that do not, and for bin counts
// that are and are not powers of two.
#include "cell_statistics.hpp"
#include "low_variation_region.hpp"

#include <monocle/plugins/common/entropy.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <tuple>

namespace {

namespace av = monocle::agents::appearance_variation;

cv::Mat image_of(const std::string& kind, const cv::Size& size) {
  cv::Mat gray(size, CV_8UC1);
  if (kind == "noise") {
    cv::RNG random(7);
    random.fill(gray, cv::RNG::UNIFORM, 0, 256);
  } else if (kind == "flat") {
    gray.setTo(137);
  } else {  // structured: a gradient, a bright box and a dark band
    for (int y = 0; y < gray.rows; ++y) {
      for (int x = 0; x < gray.cols; ++x) gray.at<uint8_t>(y, x) = static_cast<uint8_t>(x + y / 2);
    }
    cv::rectangle(gray, {gray.cols / 3, gray.rows / 4, gray.cols / 4, gray.rows / 3}, 250, -1);
    cv::line(gray, {0, gray.rows - 10}, {gray.cols, gray.rows / 2}, 3, 7);
  }
  return gray;
}

cv::Mat gradient_of(const cv::Mat& gray) {
  cv::Mat dx;
  cv::Mat dy;
  cv::Mat magnitude;
  av::gradient_magnitude(gray, dx, dy, magnitude);
  return magnitude;
}

// image kind, width, height, columns, rows, bins
using Case = std::tuple<std::string, int, int, int, int, int>;

class CellStatisticsMatch : public ::testing::TestWithParam<Case> {};

TEST_P(CellStatisticsMatch, AsThePerCellOpenCvCalls) {
  const auto& [kind, width, height, columns, rows, bins] = GetParam();
  const cv::Mat gray = image_of(kind, {width, height});
  const cv::Mat gradient = gradient_of(gray);
  av::CellStatistics statistics(columns, rows, bins);
  // Twice: the second run reuses the buffers and must not carry anything over.
  statistics.compute(image_of("noise", {width, height}),
                     gradient_of(image_of("noise", {width, height})));
  statistics.compute(gray, gradient);

  const av::LowVariationRegionFinder grid(columns, rows, bins, av::PlainCellRule{});
  monocle::plugins::common::GrayEntropy entropy(bins);
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      const cv::Rect cell = grid.cell_rect(gray.size(), column, row);
      const std::string where = "cell " + std::to_string(column) + "," + std::to_string(row);
      EXPECT_EQ(statistics.mean_gray(column, row), cv::mean(gray(cell))[0]) << where;
      // cv::mean adds floats in float blocks, CellStatistics in double: equal
      // to float precision (the finder keeps the mean as a float anyway).
      const double mean_gradient = cv::mean(gradient(cell))[0];
      EXPECT_NEAR(statistics.mean_gradient(column, row), mean_gradient,
                  1e-6 * std::max(1.0, mean_gradient))
          << where;
      EXPECT_EQ(statistics.entropy_bits(column, row), entropy.bits(gray(cell))) << where;
    }
  }
}

std::string case_name(const ::testing::TestParamInfo<Case>& test_case) {
  const auto& [kind, width, height, columns, rows, bins] = test_case.param;
  return kind + "_" + std::to_string(width) + "x" + std::to_string(height) + "_grid" +
         std::to_string(columns) + "x" + std::to_string(rows) + "_bins" + std::to_string(bins);
}

INSTANTIATE_TEST_SUITE_P(ImagesGridsAndBins, CellStatisticsMatch,
                         ::testing::Values(Case{"noise", 160, 120, 16, 12, 32},
                                           Case{"flat", 160, 120, 16, 12, 32},
                                           Case{"structured", 160, 120, 16, 12, 32},
                                           Case{"structured", 163, 97, 7, 5, 24},
                                           Case{"noise", 192, 144, 16, 12, 256},
                                           Case{"structured", 40, 30, 16, 12, 8}),
                         case_name);

TEST(CellStatistics, RefusesAnEmptyGridAndBadBins) {
  EXPECT_THROW(av::CellStatistics(0, 12, 32), std::invalid_argument);
  EXPECT_THROW(av::CellStatistics(16, 12, 1), std::invalid_argument);
  EXPECT_THROW(av::CellStatistics(16, 12, 257), std::invalid_argument);
}

}  // namespace
