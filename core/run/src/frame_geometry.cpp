#include "frame_geometry.hpp"

#include <cmath>
#include <numbers>

namespace monocle {

monocle_camera camera_for(const CameraSettings& camera, int width, int height) noexcept {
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

monocle_danger danger_for(const DangerSettings& danger) noexcept {
  monocle_danger abi{};
  abi.struct_size = sizeof(abi);
  abi.distance_m = danger.distance_m;
  abi.ttc_s = danger.ttc_s;
  return abi;
}

}  // namespace monocle
