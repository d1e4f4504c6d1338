#include "tracking_image.hpp"

#include <monocle/sdk/small_gray.hpp>

namespace monocle::agents::optical_flow {

const cv::Mat& TrackingImage::update(const cv::Mat& gray) {
  factor_ = width_px_ > 0 ? sdk::reduction_factor(gray.cols, width_px_) : 1;
  frame_size_ = gray.size();
  if (factor_ == 1) {
    image_ = gray;
  } else {
    sdk::reduce_by(gray, factor_, reduced_);
    image_ = reduced_;
  }
  return image_;
}

cv::Point2d TrackingImage::to_frame(const cv::Point2d& point) const noexcept {
  // Tracking pixel i averages frame pixels [i f, (i + 1) f): its centre is at
  // (i + 0.5) f - 0.5 in frame pixels.
  if (factor_ == 1) return point;  // exactly: (x + 0.5) - 0.5 may round differently
  const double scale = factor_;
  return {((point.x + 0.5) * scale) - 0.5, ((point.y + 0.5) * scale) - 0.5};
}

cv::Rect TrackingImage::to_frame(const cv::Rect& box) const noexcept {
  const cv::Rect scaled(box.x * factor_, box.y * factor_, box.width * factor_,
                        box.height * factor_);
  return scaled & cv::Rect(cv::Point(0, 0), frame_size_);
}

plugins::common::FloorCamera TrackingImage::in_tracking_pixels(
    const plugins::common::FloorCamera& camera) const noexcept {
  if (factor_ == 1) return camera;
  plugins::common::FloorCamera scaled = camera;
  const double scale = factor_;
  scaled.fx = camera.fx / scale;
  scaled.fy = camera.fy / scale;
  scaled.cx = ((camera.cx + 0.5) / scale) - 0.5;
  scaled.cy = ((camera.cy + 0.5) / scale) - 0.5;
  return scaled;
}

}  // namespace monocle::agents::optical_flow
