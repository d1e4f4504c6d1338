#include "monocle/plugins/common/working_image.hpp"

#include <monocle/sdk/opencv.hpp>
#include <monocle/sdk/small_gray.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace monocle::plugins::common {

WorkingImage::WorkingImage(int width, double blur_sigma) : width_(width), blur_sigma_(blur_sigma) {
  if (width < 16) throw std::invalid_argument("working width must be at least 16 px");
}

bool WorkingImage::update(const monocle_frame& frame) {
  const cv::Mat source = sdk::gray_of(frame);
  if (source.empty() || source.type() != CV_8UC1) {
    has_frame_ = false;
    return false;
  }
  const cv::Mat given = sdk::small_gray_of(frame);
  // The same sequence number on the same pixels is the same frame: reuse
  // (a borrowed image is taken again from this call's frame: the host lends
  // its pixels per call).
  if (has_frame_ && sequence_ == frame.sequence && source_data_ == frame.gray.data) {
    if (borrowed_) image_ = given;
    return !image_.empty();
  }

  const int width = std::min(width_, source.cols);
  const int height = std::max(
      1, static_cast<int>(std::lround(source.rows * static_cast<double>(width) / source.cols)));
  const cv::Size size(width, height);
  // The host's image is OpenCV's area average by a whole factor: when that
  // factor divides the frame exactly into our size, it is the very pixels
  // cv::resize would make here (the same scale, the same code path).
  const int factor = sdk::small_factor_of(frame);
  borrowed_ = !given.empty() && given.size() == size && factor > 1 &&
              source.cols == size.width * factor && source.rows == size.height * factor;
  if (borrowed_) {
    if (blur_sigma_ > 0.0) {
      cv::GaussianBlur(given, reduced_, cv::Size(), blur_sigma_);
      image_ = reduced_;
    } else {
      image_ = given;
    }
  } else {
    if (width == source.cols) {
      source.copyTo(reduced_);
    } else {
      cv::resize(source, reduced_, size, 0.0, 0.0, cv::INTER_AREA);
    }
    if (blur_sigma_ > 0.0) cv::GaussianBlur(reduced_, reduced_, cv::Size(), blur_sigma_);
    image_ = reduced_;
  }
  scale_x_ = static_cast<double>(source.cols) / image_.cols;
  scale_y_ = static_cast<double>(source.rows) / image_.rows;
  has_frame_ = true;
  sequence_ = frame.sequence;
  source_data_ = frame.gray.data;
  return true;
}

cv::Rect WorkingImage::to_source(const cv::Rect& working) const {
  const int x0 = static_cast<int>(std::floor(working.x * scale_x_));
  const int y0 = static_cast<int>(std::floor(working.y * scale_y_));
  const int x1 = static_cast<int>(std::ceil((working.x + working.width) * scale_x_));
  const int y1 = static_cast<int>(std::ceil((working.y + working.height) * scale_y_));
  return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace monocle::plugins::common
