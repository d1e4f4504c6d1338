// Conversion of decoded images to the BGR8/GRAY8 planes every agent expects.
#include "source_detail.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <sstream>

namespace monocle::detail {
namespace {

// Scale that maps the depth's usual full range onto 0..255: 16-bit images use
// the whole 0..65535 range, floating-point images are taken as 0..1.
double scale_to_8bit(int depth) {
  switch (depth) {
    case CV_16U:
      return 255.0 / 65535.0;
    case CV_32F:
    case CV_64F:
      return 255.0;
    default:
      return 0.0;  // no agreed meaning: refuse rather than guess
  }
}

}  // namespace

bool FramePlanes::assign(const cv::Mat& decoded, CapturedFrame& frame, std::string& why) {
  if (decoded.empty()) {
    why = "decoder returned an empty image";
    return false;
  }
  const int channels = decoded.channels();
  if (channels != 1 && channels != 3 && channels != 4) {
    why = "unsupported number of channels: " + std::to_string(channels);
    return false;
  }

  const double scale = decoded.depth() == CV_8U ? 1.0 : scale_to_8bit(decoded.depth());
  if (scale == 0.0) {
    why = "unsupported pixel depth (only 8-bit, 16-bit unsigned and floating point are read)";
    return false;
  }

  const cv::Mat* current = &decoded;
  if (channels == 4) {
    // Alpha carries nothing the agents use.
    cv::cvtColor(*current, without_alpha_, cv::COLOR_BGRA2BGR);
    current = &without_alpha_;
  }
  if (current->depth() != CV_8U) {
    current->convertTo(eight_bit_, CV_8U, scale);
    current = &eight_bit_;
  }

  frame.image = *current;  // header copy: shares the source's buffer
  if (frame.image.channels() == 1) {
    frame.gray = frame.image;
  } else {
    cv::cvtColor(frame.image, gray_, cv::COLOR_BGR2GRAY);
    frame.gray = gray_;
  }
  return true;
}

std::string size_text(const cv::Mat& image) {
  return std::to_string(image.cols) + "x" + std::to_string(image.rows);
}

std::string fps_text(double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps)) return "unknown fps";
  std::ostringstream out;
  out.precision(4);  // 29.97, 30, 12.5: no trailing noise from the container
  out << fps << " fps";
  return out.str();
}

}  // namespace monocle::detail
