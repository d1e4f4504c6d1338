// monocle SDK: zero-copy OpenCV views of ABI images.
//
// The returned cv::Mat is a header over host-owned pixels: valid only for the
// call the frame was passed to, and read-only by contract (the ABI gives a
// const pointer; OpenCV's Mat has no const view type, hence the cast).
#ifndef MONOCLE_SDK_OPENCV_HPP
#define MONOCLE_SDK_OPENCV_HPP

#include <monocle/agent_abi.h>

#include <opencv2/core.hpp>

namespace monocle::sdk {

inline cv::Mat view_of(const monocle_image_view& image) {
  if (image.data == nullptr || image.width <= 0 || image.height <= 0) return {};
  const int type = image.format == MONOCLE_PIXEL_BGR8 ? CV_8UC3 : CV_8UC1;
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-const-cast): read-only by contract.
  return {image.height, image.width, type, const_cast<uint8_t*>(image.data),
          static_cast<size_t>(image.stride_bytes)};
}

inline cv::Mat gray_of(const monocle_frame& frame) {
  return view_of(frame.gray);
}

// The other direction, for hosts and tests building frames: a borrowed view
// of an 8-bit, 1- or 3-channel (BGR) cv::Mat, valid while the Mat's pixels are.
inline monocle_image_view image_view_of(const cv::Mat& image) {
  monocle_image_view view{};
  view.data = image.data;
  view.width = image.cols;
  view.height = image.rows;
  view.stride_bytes = static_cast<int32_t>(image.step[0]);
  view.format = image.channels() == 3 ? MONOCLE_PIXEL_BGR8 : MONOCLE_PIXEL_GRAY8;
  return view;
}

}  // namespace monocle::sdk

#endif  // MONOCLE_SDK_OPENCV_HPP
