#include "test_frame.hpp"

#include <opencv2/imgproc.hpp>

namespace monocle::test {

monocle_image_view view_of(const cv::Mat& image) {
  monocle_image_view view{};
  view.data = image.data;
  view.width = image.cols;
  view.height = image.rows;
  view.stride_bytes = static_cast<int32_t>(image.step[0]);
  view.format = image.channels() == 3 ? MONOCLE_PIXEL_BGR8 : MONOCLE_PIXEL_GRAY8;
  return view;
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
