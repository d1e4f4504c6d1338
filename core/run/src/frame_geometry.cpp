#include "frame_geometry.hpp"

#include <spdlog/fmt/fmt.h>

#include <cmath>
#include <numbers>

namespace monocle {
namespace {

// Calibrated and delivered sizes whose aspect ratios differ by less than
// this share are the same picture resized (rounding of odd sizes).
constexpr double kAspectTolerance = 0.01;

}  // namespace

monocle_camera camera_for(const CameraSettings& given, int width, int height) noexcept {
  const CameraSettings camera = intrinsics_at_size(given, width, height);
  monocle_camera abi{};
  abi.struct_size = sizeof(abi);
  abi.height_m = camera.height_m;
  const double half_width = 0.5 * static_cast<double>(width);
  const double half_height = 0.5 * static_cast<double>(height);
  if (camera.fx.has_value()) {
    abi.fx = *camera.fx;
    abi.fy = camera.fy.value_or(*camera.fx);
    abi.cx = camera.cx.value_or(half_width);
    abi.cy = camera.cy.value_or(half_height);
  } else {
    const double hfov_rad = camera.hfov_deg.value_or(60.0) * std::numbers::pi / 180.0;
    abi.fx = half_width / std::tan(0.5 * hfov_rad);
    abi.fy = abi.fx;
    abi.cx = half_width;
    abi.cy = half_height;
  }
  abi.k1 = camera.k1;
  abi.k2 = camera.k2;
  return abi;
}

std::optional<std::string> camera_size_warning(const CameraSettings& camera, int width,
                                               int height) {
  if (!camera.fx.has_value() || width <= 0 || height <= 0) return std::nullopt;
  if (camera.image_width.has_value() && camera.image_height.has_value()) {
    const double calibrated = static_cast<double>(*camera.image_width) / *camera.image_height;
    const double frames = static_cast<double>(width) / height;
    if (std::abs(frames / calibrated - 1.0) <= kAspectTolerance) return std::nullopt;
    return fmt::format(
        "the camera's intrinsics were calibrated at {}x{} and the frames are {}x{}, another "
        "aspect ratio: they are scaled per axis, which is right for a resized stream but not for "
        "a cropped one; if the source crops, give fx, fy, cx, cy for the frames' size",
        *camera.image_width, *camera.image_height, width, height);
  }
  const bool cx_outside = camera.cx.has_value() && *camera.cx > width;
  const bool cy_outside = camera.cy.has_value() && *camera.cy > height;
  if (!cx_outside && !cy_outside) return std::nullopt;
  return fmt::format(
      "the camera's principal point ({}, {}) lies outside the {}x{} frames: the intrinsics look "
      "calibrated at another size; give that size as 'image_width' and 'image_height' in the "
      "camera section and they are scaled to the frames",
      camera.cx.value_or(0.5 * width), camera.cy.value_or(0.5 * height), width, height);
}

monocle_danger danger_for(const DangerSettings& danger) noexcept {
  monocle_danger abi{};
  abi.struct_size = sizeof(abi);
  abi.distance_m = danger.distance_m;
  abi.ttc_s = danger.ttc_s;
  return abi;
}

}  // namespace monocle
