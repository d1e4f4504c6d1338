// The host's own reduction of the gray plane to the small gray image
// (monocle/run/gray_reduction.hpp): the bytes of OpenCV's area resize, which
// sdk::reduce_by (and so any agent reducing the plane itself) makes.
#include "monocle/run/gray_reduction.hpp"

#include <monocle/sdk/small_gray.hpp>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace {

using monocle::reduce_gray_by;

cv::Mat opencv_area(const cv::Mat& source, int factor) {
  cv::Mat out;
  const double scale = 1.0 / factor;
  cv::resize(source, out, cv::Size(), scale, scale, cv::INTER_AREA);
  return out;
}

void expect_opencv_bytes(const cv::Mat& source, int factor, const std::string& what) {
  cv::Mat ours;
  reduce_gray_by(source, factor, ours);
  const cv::Mat theirs = opencv_area(source, factor);
  ASSERT_EQ(ours.size(), theirs.size()) << what;
  ASSERT_EQ(ours.type(), theirs.type()) << what;
  EXPECT_EQ(cv::countNonZero(ours != theirs), 0) << what;
}

// Noise of both kinds, at the sizes the host meets (640x480 by 4, 1280x720
// by 8), wider than one pass (2048 and 4096 columns) and by 16.
TEST(GrayReduction, PowerOfTwoFactorsGiveOpenCVsBytes) {
  cv::RNG random(7);
  for (const int factor : {4, 8, 16}) {
    for (const cv::Size size : {cv::Size(640, 480), cv::Size(1280, 720), cv::Size(2048, 1536),
                                cv::Size(4096, 64), cv::Size(16, 16)}) {
      if (size.width % factor != 0 || size.height % factor != 0) continue;
      cv::Mat image(size, CV_8UC1);
      for (int round = 0; round < 4; ++round) {
        if (round % 2 == 0) {
          random.fill(image, cv::RNG::UNIFORM, 0, 256);
        } else {
          random.fill(image, cv::RNG::NORMAL, 128, 40);
        }
        expect_opencv_bytes(image, factor,
                            std::to_string(size.width) + "x" + std::to_string(size.height) +
                                " by " + std::to_string(factor) + ", round " +
                                std::to_string(round));
      }
    }
  }
}

// Every block sum of the factor-4 case in turn, ties included: a sum of
// 8 + 16 k is k + 0.5 and rounds to the even neighbour, as OpenCV rounds.
TEST(GrayReduction, TiesRoundToEvenAsOpenCVDoes) {
  cv::Mat image(4, 4 * 4081, CV_8UC1, cv::Scalar(0));
  for (int sum = 0; sum <= 16 * 255; ++sum) {
    int left = sum;
    for (int pixel = 0; pixel < 16; ++pixel) {
      const int value = std::min(left, 255);
      image.at<uint8_t>(pixel / 4, (sum * 4) + (pixel % 4)) = static_cast<uint8_t>(value);
      left -= value;
    }
  }
  expect_opencv_bytes(image, 4, "every sum 0..4080");
}

// A view into a larger image (rows not contiguous), a reused output of
// another size, and what the fast path does not take: other factors, sizes
// the factor does not divide, colour.
TEST(GrayReduction, ViewsReusedOutputsAndOtherCasesToo) {
  cv::RNG random(11);
  cv::Mat wide(496, 680, CV_8UC1);
  random.fill(wide, cv::RNG::UNIFORM, 0, 256);
  expect_opencv_bytes(wide(cv::Rect(24, 8, 640, 480)), 4, "a view");

  cv::Mat out(3, 3, CV_8UC3);
  reduce_gray_by(wide(cv::Rect(0, 0, 640, 480)), 8, out);
  EXPECT_EQ(out.size(), cv::Size(80, 60));
  EXPECT_EQ(cv::countNonZero(out != opencv_area(wide(cv::Rect(0, 0, 640, 480)), 8)), 0);

  expect_opencv_bytes(wide, 2, "factor 2");
  expect_opencv_bytes(wide, 3, "factor 3");
  expect_opencv_bytes(wide, 5, "factor 5");
  expect_opencv_bytes(wide(cv::Rect(0, 0, 642, 480)), 4, "642 columns by 4");
  expect_opencv_bytes(wide(cv::Rect(0, 0, 640, 482)), 8, "482 rows by 8");

  cv::Mat in_place = wide(cv::Rect(0, 0, 640, 480)).clone();
  const cv::Mat expected = opencv_area(in_place, 4);
  reduce_gray_by(in_place, 4, in_place);
  EXPECT_EQ(cv::countNonZero(in_place != expected), 0) << "in place";

  cv::Mat colour(480, 640, CV_8UC3);
  random.fill(colour, cv::RNG::UNIFORM, 0, 256);
  cv::Mat reduced;
  reduce_gray_by(colour, 4, reduced);
  EXPECT_EQ(cv::norm(reduced, opencv_area(colour, 4), cv::NORM_INF), 0.0) << "colour";
}

}  // namespace
