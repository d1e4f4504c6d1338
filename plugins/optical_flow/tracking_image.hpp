// The gray image optical_flow tracks on: the full frame, or, when
// track_width_px is set, the frame area-averaged by the whole factor that
// brings its width nearest to it.
//
// Why a working size is offered: the pyramid, FAST and the Scharr
// derivatives cost in proportion to the pixels, so a 1280-px frame costs 16
// times what a 320-px one does. Why it is not the default: on the real drone
// episodes (856 px) tracking at a third of the width gave distances half as
// accurate again (docs/agents-optical-flow.md). A whole factor keeps OpenCV's
// exact, fast area average (monocle/sdk/small_gray.hpp). Every pixel
// parameter of the agent is in tracked pixels; results leave the agent in
// frame pixels.
#ifndef MONOCLE_PLUGINS_OPTICAL_FLOW_TRACKING_IMAGE_HPP
#define MONOCLE_PLUGINS_OPTICAL_FLOW_TRACKING_IMAGE_HPP

#include <monocle/plugins/common/floor_geometry.hpp>

#include <opencv2/core.hpp>

namespace monocle::agents::optical_flow {

class TrackingImage {
 public:
  // `width_px` 0: the full frame.
  explicit TrackingImage(int width_px) noexcept : width_px_(width_px) {}

  // The image to track for the frame's gray plane `gray`: `gray` itself when
  // the factor is 1, else a reduction into a buffer kept from frame to frame
  // (nothing allocated once the size is known). Valid until the next call,
  // and, at factor 1, only while `gray` is.
  const cv::Mat& update(const cv::Mat& gray);

  // Frame pixels per tracking pixel, set by the last update().
  [[nodiscard]] int factor() const noexcept { return factor_; }
  // A point in tracking pixels (pixel centres at whole numbers, as OpenCV's
  // corners and flow) in frame pixels.
  [[nodiscard]] cv::Point2d to_frame(const cv::Point2d& point) const noexcept;
  // A box in tracking pixels as the frame pixels it covers (within the frame:
  // OpenCV rounds a reduced size, so the last tracking pixel may reach past).
  [[nodiscard]] cv::Rect to_frame(const cv::Rect& box) const noexcept;
  // The frame's camera with its intrinsics in tracking pixels, so floor
  // geometry reads tracked points directly.
  [[nodiscard]] plugins::common::FloorCamera in_tracking_pixels(
      const plugins::common::FloorCamera& camera) const noexcept;

 private:
  int width_px_;
  int factor_ = 1;
  cv::Size frame_size_;
  cv::Mat reduced_;  // the kept buffer of a reduction
  cv::Mat image_;    // what update() returned: the frame's gray or reduced_
};

}  // namespace monocle::agents::optical_flow

#endif
