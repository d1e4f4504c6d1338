// Generated frames for the tests: a floor with or without a box standing on
// it, as a monocle_frame the way the host hands one (image, gray, camera,
// danger rule), all owned by one object that outlives the calls.
#ifndef {{NAME}}_TESTS_SCENES_HPP
#define {{NAME}}_TESTS_SCENES_HPP

#include <monocle/agent_abi.h>
#include <monocle/sdk/opencv.hpp>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

namespace {{name}}::test {

inline constexpr int kWidth = 320;
inline constexpr int kHeight = 240;

// A plain floor (gray 90, a little noise), with a bright box on it from row
// `box_top` to row `box_bottom` in the middle columns when asked.
inline cv::Mat floor_scene(std::optional<int> box_top = std::nullopt, int box_bottom = 0) {
  cv::Mat gray(kHeight, kWidth, CV_8UC1);
  cv::theRNG().state = 7;
  cv::randn(gray, 90.0, 3.0);
  if (box_top.has_value()) {
    gray(cv::Rect(kWidth / 4, *box_top, kWidth / 2, box_bottom - *box_top + 1)).setTo(200);
  }
  return gray;
}

// A floor of coarse random texture: no plain strip to model.
inline cv::Mat textured_scene() {
  cv::Mat small(kHeight / 8, kWidth / 8, CV_8UC1);
  cv::theRNG().state = 11;
  cv::randu(small, 0, 256);
  cv::Mat gray;
  cv::resize(small, gray, cv::Size(kWidth, kHeight), 0, 0, cv::INTER_NEAREST);
  return gray;
}

// A camera 1 m above the floor with a 60 degree horizontal field of view.
inline monocle_camera test_camera() {
  monocle_camera camera{};
  camera.struct_size = sizeof(camera);
  camera.height_m = 1.0;
  camera.fx = camera.fy = (kWidth / 2.0) / std::tan(30.0 * std::numbers::pi / 180.0);
  camera.cx = kWidth / 2.0;
  camera.cy = kHeight / 2.0;
  return camera;
}

class TestFrame {
 public:
  // `camera` and `pitch_deg` absent: a frame with no geometry, as from an
  // ontology without a camera section.
  explicit TestFrame(cv::Mat gray, std::optional<monocle_camera> camera = std::nullopt,
                     std::optional<float> pitch_deg = std::nullopt)
      : gray_(std::move(gray)), camera_(camera) {
    cv::cvtColor(gray_, bgr_, cv::COLOR_GRAY2BGR);
    danger_.struct_size = sizeof(danger_);
    danger_.distance_m = 1.5;
    danger_.ttc_s = 2.0;
    frame_.struct_size = sizeof(frame_);
    frame_.image = monocle::sdk::image_view_of(bgr_);
    frame_.gray = monocle::sdk::image_view_of(gray_);
    frame_.orientation_known = pitch_deg.has_value() ? 1 : 0;
    frame_.pitch_deg = pitch_deg.value_or(0.0F);
    frame_.camera = camera_.has_value() ? &*camera_ : nullptr;
    frame_.danger = &danger_;
  }
  TestFrame(const TestFrame&) = delete;  // frame_ points into this object
  TestFrame& operator=(const TestFrame&) = delete;

  [[nodiscard]] const monocle_frame& frame() const { return frame_; }

 private:
  cv::Mat gray_;
  cv::Mat bgr_;
  std::optional<monocle_camera> camera_;
  monocle_danger danger_{};
  monocle_frame frame_{};
};

// One value per declared parameter, at its default, in declaration order:
// what the host hands create() when the ontology sets none.
inline std::vector<monocle_param_value> default_values(const monocle_agent_descriptor& agent) {
  std::vector<monocle_param_value> values;
  for (uint32_t i = 0; i < agent.param_count; ++i) {
    const monocle_param_decl& decl = agent.params[i];
    values.push_back({decl.key, decl.type, decl.default_number, decl.default_text});
  }
  return values;
}

}  // namespace {{name}}::test

#endif
