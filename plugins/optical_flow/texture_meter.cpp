#include "texture_meter.hpp"

#include <opencv2/imgproc.hpp>

namespace monocle::agents::optical_flow {

double TextureMeter::textured_share(const monocle_frame& frame) {
  // Area averaging also suppresses pixel noise that is no texture.
  if (!small_.update(frame)) return 0.0;
  const cv::Mat& small = small_.gray();
  cv::Sobel(small, dx_, CV_16S, 1, 0, 3);
  cv::Sobel(small, dy_, CV_16S, 0, 1, 3);
  // A 3x3 Sobel answers 8 g to a ramp of slope g: scale back to gray levels/px.
  constexpr double kSobelGain = 1.0 / 8.0;
  cv::convertScaleAbs(dx_, abs_dx_, kSobelGain);
  cv::convertScaleAbs(dy_, abs_dy_, kSobelGain);
  cv::add(abs_dx_, abs_dy_, magnitude_);
  cv::threshold(magnitude_, textured_, settings_.gradient_threshold, 255.0, cv::THRESH_BINARY);
  return static_cast<double>(cv::countNonZero(textured_)) / static_cast<double>(textured_.total());
}

}  // namespace monocle::agents::optical_flow
