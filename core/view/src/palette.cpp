#include "monocle/view/palette.hpp"

#include <opencv2/imgproc.hpp>

#include <array>

namespace monocle {

cv::Scalar agent_colour(size_t index) {
  static const std::array<cv::Scalar, 6> palette{
      cv::Scalar(200, 110, 20), cv::Scalar(30, 140, 240), cv::Scalar(60, 160, 40),
      cv::Scalar(160, 60, 170), cv::Scalar(40, 40, 200),  cv::Scalar(120, 120, 120)};
  return palette[index % palette.size()];
}

void put_text(cv::Mat& canvas, const std::string& text, cv::Point at, double scale,
              const cv::Scalar& colour, int thickness) {
  cv::putText(canvas, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thickness, cv::LINE_AA);
}

}  // namespace monocle
