// The SDK's whole-factor reduction (monocle/sdk/small_gray.hpp), which the
// host's small gray image and the agents' own working images share.
#include <monocle/sdk/small_gray.hpp>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace {

using monocle::sdk::reduce_by;
using monocle::sdk::reduction_factor;

TEST(SmallGray, FactorIsTheWholeNumberNearestToTheTarget) {
  EXPECT_EQ(reduction_factor(320, 160), 2);
  EXPECT_EQ(reduction_factor(640, 160), 4);
  EXPECT_EQ(reduction_factor(1280, 160), 8);
  EXPECT_EQ(reduction_factor(856, 160), 5) << "5.35 rounds to 5";
  EXPECT_EQ(reduction_factor(640, 192), 3) << "3.33 rounds to 3";
  EXPECT_EQ(reduction_factor(100, 160), 1) << "never enlarges";
  EXPECT_EQ(reduction_factor(0, 160), 1);
  EXPECT_EQ(reduction_factor(640, 0), 1);
}

TEST(SmallGray, ReductionAveragesWholeBlocks) {
  cv::Mat image(8, 12, CV_8UC1);
  cv::randu(image, 0, 256);
  cv::Mat small;
  reduce_by(image, 4, small);
  ASSERT_EQ(small.size(), cv::Size(3, 2));
  for (int y = 0; y < small.rows; ++y) {
    for (int x = 0; x < small.cols; ++x) {
      const double mean = cv::mean(image(cv::Rect(x * 4, y * 4, 4, 4)))[0];
      EXPECT_NEAR(small.at<uint8_t>(y, x), mean, 0.5 + 1e-9) << x << "," << y;
    }
  }
}

TEST(SmallGray, ColourIsReducedToTheSameSizeAsGray) {
  cv::Mat colour(480, 856, CV_8UC3, cv::Scalar(10, 20, 30));
  cv::Mat gray(480, 856, CV_8UC1, cv::Scalar(40));
  cv::Mat small_colour;
  cv::Mat small_gray;
  reduce_by(colour, 5, small_colour);
  reduce_by(gray, 5, small_gray);
  EXPECT_EQ(small_colour.size(), small_gray.size());
  EXPECT_EQ(small_gray.size(), cv::Size(171, 96));
  EXPECT_EQ(small_colour.at<cv::Vec3b>(95, 170), cv::Vec3b(10, 20, 30)) << "the partial block";
}

TEST(SmallGray, FactorOneCopies) {
  const cv::Mat image(6, 6, CV_8UC1, cv::Scalar(7));
  cv::Mat copy;
  reduce_by(image, 1, copy);
  EXPECT_EQ(copy.size(), image.size());
  EXPECT_NE(copy.data, image.data);
  EXPECT_EQ(cv::norm(copy, image, cv::NORM_INF), 0.0);
}

}  // namespace
