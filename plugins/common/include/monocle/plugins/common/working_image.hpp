// The reduced gray image the surface agents analyse.
//
// Why reduce: area averaging over k x k source pixels divides sensor noise by
// k (a noisy plain wall keeps a low entropy), and every later step (cells,
// Sobel, back-projection) costs k^2 less. When the host's small gray image
// (ABI revision 4) has exactly the working size, which it has at the usual
// 320, 640 and 1280 px widths for a 160-px working width, the agent borrows it
// instead of reducing again: the same OpenCV area average of the same pixels,
// so the answers are the same either way. Buffers are members, so after the
// first frame of a given size nothing is allocated.
#ifndef MONOCLE_PLUGINS_COMMON_WORKING_IMAGE_HPP
#define MONOCLE_PLUGINS_COMMON_WORKING_IMAGE_HPP

#include <monocle/agent_abi.h>

#include <opencv2/core.hpp>

#include <cstdint>

namespace monocle::plugins::common {

class WorkingImage {
 public:
  // `width` is the working width in pixels; the height keeps the aspect ratio.
  // `blur_sigma` (working pixels, 0 = none) smooths what area averaging leaves.
  WorkingImage(int width, double blur_sigma);

  // Rebuilds the image from `frame` unless it was already built for this
  // frame sequence number (evaluate_confidence and process share it).
  // Returns false when the frame has no usable gray plane.
  bool update(const monocle_frame& frame);

  // Valid until the next update(), and, when borrowed from the host's small
  // gray image, only during the call the frame was passed to.
  [[nodiscard]] const cv::Mat& gray() const noexcept { return image_; }
  // True when gray() is the host's small gray image, not a reduction of our own.
  [[nodiscard]] bool borrowed() const noexcept { return borrowed_; }
  // Maps a rectangle in working pixels back to source pixels (covering it).
  [[nodiscard]] cv::Rect to_source(const cv::Rect& working) const;

 private:
  int width_;
  double blur_sigma_;
  cv::Mat reduced_;  // our own reduction (and blur), when not borrowed
  cv::Mat image_;    // what gray() shows: reduced_, or a header over the host's pixels
  // Source pixels per working pixel, for to_source().
  double scale_x_ = 1.0;
  double scale_y_ = 1.0;
  bool borrowed_ = false;
  bool has_frame_ = false;
  uint64_t sequence_ = 0;
  const uint8_t* source_data_ = nullptr;
};

}  // namespace monocle::plugins::common

#endif
