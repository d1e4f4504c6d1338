// plugins/common's WorkingImage: the agents' reduced gray image, borrowed
// from the host's small gray image (ABI revision 4) exactly when that image
// is the one the agent would make, and made by the agent otherwise.
#include <monocle/plugins/common/working_image.hpp>
#include <monocle/sdk/opencv.hpp>
#include <monocle/sdk/small_gray.hpp>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace {

using monocle::plugins::common::WorkingImage;

// A frame of `gray`, with the host's small gray image when `with_small`.
struct HostFrame {
  HostFrame(cv::Mat gray_plane, bool with_small) : gray(std::move(gray_plane)) {
    frame.struct_size = sizeof(frame);
    frame.sequence = 7;
    frame.gray = monocle::sdk::image_view_of(gray);
    frame.image = frame.gray;
    if (with_small) {
      const int factor = monocle::sdk::reduction_factor(gray.cols, MONOCLE_SMALL_GRAY_WIDTH);
      monocle::sdk::reduce_by(gray, factor, small);
      frame.small_gray = monocle::sdk::image_view_of(small);
      frame.small_factor = factor;
    }
  }
  cv::Mat gray;
  cv::Mat small;
  monocle_frame frame{};
};

cv::Mat noise(int width, int height) {
  cv::Mat image(height, width, CV_8UC1);
  cv::randu(image, 0, 256);
  return image;
}

// What the agents made before revision 4: cv::resize to the exact width.
cv::Mat own_reduction(const cv::Mat& gray, int width, double blur_sigma) {
  const int height =
      static_cast<int>(std::lround(gray.rows * static_cast<double>(width) / gray.cols));
  cv::Mat reduced;
  cv::resize(gray, reduced, cv::Size(width, height), 0.0, 0.0, cv::INTER_AREA);
  if (blur_sigma > 0.0) cv::GaussianBlur(reduced, reduced, cv::Size(), blur_sigma);
  return reduced;
}

TEST(WorkingImage, BorrowsTheHostsSmallGrayWhenItIsTheSameReduction) {
  for (const cv::Size size : {cv::Size(320, 240), cv::Size(640, 480), cv::Size(1280, 720)}) {
    for (const double blur : {0.0, 0.8}) {
      const HostFrame host(noise(size.width, size.height), true);
      WorkingImage working(160, blur);
      ASSERT_TRUE(working.update(host.frame));
      EXPECT_TRUE(working.borrowed()) << size;
      if (blur == 0.0) {
        EXPECT_EQ(working.gray().data, host.small.data) << "no copy";
      }
      EXPECT_EQ(cv::norm(working.gray(), own_reduction(host.gray, 160, blur), cv::NORM_INF), 0.0)
          << size << " blur " << blur;
    }
  }
}

TEST(WorkingImage, ReducesItselfWhenTheHostsImageIsAnotherOne) {
  // 856 px: the host's factor 5 gives 171 px; 642 px: 160 px, but not 642 / 4.
  for (const cv::Size size : {cv::Size(856, 480), cv::Size(642, 480)}) {
    const HostFrame host(noise(size.width, size.height), true);
    WorkingImage working(160, 0.0);
    ASSERT_TRUE(working.update(host.frame));
    EXPECT_FALSE(working.borrowed()) << size;
    EXPECT_EQ(cv::norm(working.gray(), own_reduction(host.gray, 160, 0.0), cv::NORM_INF), 0.0);
  }
  // Another working width than the host's.
  const HostFrame host(noise(640, 480), true);
  WorkingImage wider(192, 0.0);
  ASSERT_TRUE(wider.update(host.frame));
  EXPECT_FALSE(wider.borrowed());
  EXPECT_EQ(wider.gray().cols, 192);
}

TEST(WorkingImage, ReducesItselfFromAnOlderHost) {
  const HostFrame host(noise(640, 480), false);
  WorkingImage working(160, 0.0);
  ASSERT_TRUE(working.update(host.frame));
  EXPECT_FALSE(working.borrowed());
  EXPECT_EQ(cv::norm(working.gray(), own_reduction(host.gray, 160, 0.0), cv::NORM_INF), 0.0);
}

}  // namespace
