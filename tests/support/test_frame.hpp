// Builds ABI frames over cv::Mat images for tests, the way the host does.
#ifndef MONOCLE_TESTS_TEST_FRAME_HPP
#define MONOCLE_TESTS_TEST_FRAME_HPP

#include <monocle/agent_abi.h>

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>

namespace monocle::test {

// Owns the pixels a monocle_frame points at. Keep it alive while the frame is used.
class TestFrame {
 public:
  // `image` is BGR8 or GRAY8; the gray plane is derived like the host does.
  TestFrame(const cv::Mat& image, uint64_t sequence, double timestamp_s,
            std::optional<float> pitch_deg = std::nullopt, float roll_deg = 0.0F);

  [[nodiscard]] const monocle_frame& frame() const noexcept { return frame_; }
  [[nodiscard]] const cv::Mat& gray() const noexcept { return gray_; }

 private:
  cv::Mat image_;
  cv::Mat gray_;
  monocle_frame frame_{};
};

monocle_image_view view_of(const cv::Mat& image);

}  // namespace monocle::test

#endif
