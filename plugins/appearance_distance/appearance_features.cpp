#include "appearance_features.hpp"

#include <monocle/plugins/common/orientation.hpp>
#include <monocle/sdk/opencv.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace monocle::agents::appearance_distance {

AppearanceFeatures::AppearanceFeatures(const FeatureSettings& settings)
    : settings_(settings), working_(settings.working_width, 0.0) {}

int AppearanceFeatures::dimension() const noexcept {
  return settings_.grid_columns * settings_.grid_rows * kPerCell + kPerFrame;
}

std::string AppearanceFeatures::signature() const {
  char text[128];
  std::snprintf(text, sizeof(text), "grid=%dx%d,width=%d,region=%.3f,per_cell=%d,per_frame=%d",
                settings_.grid_columns, settings_.grid_rows, settings_.working_width,
                settings_.region_width_share, kPerCell, kPerFrame);
  return text;
}

cv::Rect AppearanceFeatures::region_in_working() const {
  const cv::Size size = working_.gray().size();
  const int width =
      std::clamp(static_cast<int>(std::lround(size.width * settings_.region_width_share)),
                 settings_.grid_columns, size.width);
  return {(size.width - width) / 2, 0, width, size.height};
}

cv::Rect AppearanceFeatures::region_in_frame() const {
  if (working_.gray().empty()) return {};
  return working_.to_source(region_in_working());
}

void AppearanceFeatures::update_saturation(const monocle_frame& frame) {
  const monocle_image_view& image = frame.image;
  if (image.data == nullptr || image.format != MONOCLE_PIXEL_BGR8) {
    // A gray source has no colour: saturation 0 everywhere, the same for
    // every frame, so it neither helps nor misleads the neighbours.
    saturation_.create(working_.gray().size(), CV_8UC1);  // reused from frame to frame
    saturation_.setTo(cv::Scalar::all(0));
    return;
  }
  const cv::Mat source = sdk::view_of(image);  // borrowed for this call, read only
  cv::resize(source, colour_, working_.gray().size(), 0.0, 0.0, cv::INTER_AREA);
  cv::cvtColor(colour_, hsv_, cv::COLOR_BGR2HSV);
  cv::extractChannel(hsv_, saturation_, 1);
}

std::optional<Features> AppearanceFeatures::compute(const monocle_frame& frame) {
  Features features;
  if (!compute(frame, features)) return std::nullopt;
  return features;
}

bool AppearanceFeatures::compute(const monocle_frame& frame, Features& into) {
  if (!working_.update(frame)) return false;
  const cv::Mat& gray = working_.gray();
  cv::Sobel(gray, gradient_x_, CV_32F, 1, 0);
  cv::Sobel(gray, gradient_y_, CV_32F, 0, 1);
  cv::magnitude(gradient_x_, gradient_y_, magnitude_);
  update_saturation(frame);

  const cv::Rect region = region_in_working();
  Features& features = into;
  features.clear();
  features.reserve(static_cast<size_t>(dimension()));
  for (int row = 0; row < settings_.grid_rows; ++row) {
    const int y0 = region.y + region.height * row / settings_.grid_rows;
    const int y1 = region.y + region.height * (row + 1) / settings_.grid_rows;
    for (int column = 0; column < settings_.grid_columns; ++column) {
      const int x0 = region.x + region.width * column / settings_.grid_columns;
      const int x1 = region.x + region.width * (column + 1) / settings_.grid_columns;
      const cv::Rect cell(x0, y0, std::max(1, x1 - x0), std::max(1, y1 - y0));
      cv::Scalar mean;
      cv::Scalar deviation;
      cv::meanStdDev(gray(cell), mean, deviation);
      // Scaled to about 0..1; the model standardises each dimension anyway,
      // the scale only keeps the saved numbers readable.
      features.push_back(static_cast<float>(mean[0] / 255.0));
      features.push_back(static_cast<float>(deviation[0] / 64.0));
      features.push_back(static_cast<float>(cv::mean(magnitude_(cell))[0] / 256.0));
      features.push_back(static_cast<float>(cv::mean(saturation_(cell))[0] / 255.0));
    }
  }
  // Looking down, the same appearance means a nearer floor point.
  const std::optional<double> pitch = plugins::common::downward_pitch_deg(frame);
  features.push_back(static_cast<float>(pitch.value_or(0.0) / 90.0));
  return true;
}

}  // namespace monocle::agents::appearance_distance
