#include "test_frame.hpp"

#include <monocle/sdk/opencv.hpp>

#include <opencv2/imgproc.hpp>

namespace monocle::test {

monocle_image_view view_of(const cv::Mat& image) {
  return sdk::image_view_of(image);
}

TestFrame::TestFrame(const cv::Mat& image, uint64_t sequence, double timestamp_s,
                     std::optional<float> pitch_deg, float roll_deg)
    : image_(image.clone()) {
  if (image_.channels() == 3) {
    cv::cvtColor(image_, gray_, cv::COLOR_BGR2GRAY);
  } else {
    gray_ = image_;
  }
  frame_.struct_size = sizeof(monocle_frame);
  frame_.sequence = sequence;
  frame_.timestamp_s = timestamp_s;
  frame_.image = view_of(image_);
  frame_.gray = view_of(gray_);
  frame_.orientation_known = pitch_deg.has_value() ? 1 : 0;
  frame_.pitch_deg = pitch_deg.value_or(0.0F);
  frame_.roll_deg = roll_deg;
}

}  // namespace monocle::test
