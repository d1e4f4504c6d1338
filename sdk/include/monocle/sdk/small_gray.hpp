// monocle SDK: the small gray image of ABI revision 4, and the one reduction
// both the host and the agents use, so an agent that makes its own small
// image (an older host, another working width) gets the pixels the host
// would have given.
//
// Why whole factors: OpenCV's area resize averages k x k blocks exactly and
// fast when the scale is a whole number; a fractional scale (640 -> 192)
// takes its general path, several times slower, and mixes partial pixels.
#ifndef MONOCLE_SDK_SMALL_GRAY_HPP
#define MONOCLE_SDK_SMALL_GRAY_HPP

#include <monocle/agent_abi.h>
#include <monocle/sdk/opencv.hpp>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace monocle::sdk {

// The whole number nearest to width / target_width, at least 1: the factor
// that brings an image `width` pixels wide closest to `target_width`.
inline int reduction_factor(int width, int target_width) noexcept {
  if (width <= 0 || target_width <= 0) return 1;
  const double exact = static_cast<double>(width) / target_width;
  return std::max(1, static_cast<int>(std::lround(exact)));
}

// Area-averages `source` (any 8-bit type) over factor x factor blocks into
// `out`, which is reused when its size and type already match. A factor of 1
// copies. The size is OpenCV's for fx = fy = 1 / factor (rounded).
inline void reduce_by(const cv::Mat& source, int factor, cv::Mat& out) {
  if (factor <= 1) {
    source.copyTo(out);
    return;
  }
  const double scale = 1.0 / factor;
  cv::resize(source, out, cv::Size(), scale, scale, cv::INTER_AREA);
}

// The frame's small gray image when the host derived one (revision 4, some
// agent of the run declared MONOCLE_READS_SMALL_GRAY), else an empty Mat.
// A header over the host's pixels, read-only and valid for the call.
inline cv::Mat small_gray_of(const monocle_frame& frame) {
  if (!MONOCLE_STRUCT_HAS(&frame, monocle_frame, small_factor) || frame.small_factor < 1) {
    return {};
  }
  return view_of(frame.small_gray);
}

// The factor of small_gray_of(frame), 0 when there is none.
inline int small_factor_of(const monocle_frame& frame) noexcept {
  if (!MONOCLE_STRUCT_HAS(&frame, monocle_frame, small_factor)) return 0;
  return frame.small_gray.data != nullptr ? frame.small_factor : 0;
}

}  // namespace monocle::sdk

#endif  // MONOCLE_SDK_SMALL_GRAY_HPP
