#include <monocle/plugins/common/floor_geometry.hpp>

#include <cmath>
#include <limits>
#include <numbers>

namespace monocle::plugins::common {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// Brown's radial model inverted by fixed-point iteration: distortion within
// the ontology's bounds converges in a few steps.
cv::Point2d undistort(const FloorCamera& camera, cv::Point2d distorted) {
  if (camera.k1 == 0.0 && camera.k2 == 0.0) return distorted;
  cv::Point2d point = distorted;
  for (int step = 0; step < 20; ++step) {
    const double r2 = point.x * point.x + point.y * point.y;
    const double factor = 1.0 + camera.k1 * r2 + camera.k2 * r2 * r2;
    if (!(factor > 0.0)) break;
    point = distorted / factor;
  }
  return point;
}

cv::Point2d distort(const FloorCamera& camera, cv::Point2d point) {
  const double r2 = point.x * point.x + point.y * point.y;
  return point * (1.0 + camera.k1 * r2 + camera.k2 * r2 * r2);
}

// World direction of a camera-frame direction: roll about the optical axis
// first, then pitch about the camera's x axis.
cv::Vec3d to_world(const FloorCamera& camera, cv::Vec3d ray) {
  const double cr = std::cos(camera.roll_rad);
  const double sr = std::sin(camera.roll_rad);
  const cv::Vec3d rolled(ray[0] * cr - ray[1] * sr, ray[0] * sr + ray[1] * cr, ray[2]);
  const double down = -camera.pitch_rad;  // positive looking down
  const double cp = std::cos(down);
  const double sp = std::sin(down);
  return {rolled[0], rolled[1] * cp + rolled[2] * sp, -rolled[1] * sp + rolled[2] * cp};
}

cv::Vec3d to_camera(const FloorCamera& camera, cv::Vec3d world) {
  const double down = -camera.pitch_rad;
  const double cp = std::cos(down);
  const double sp = std::sin(down);
  const cv::Vec3d unpitched(world[0], world[1] * cp - world[2] * sp, world[1] * sp + world[2] * cp);
  const double cr = std::cos(camera.roll_rad);
  const double sr = std::sin(camera.roll_rad);
  return {unpitched[0] * cr + unpitched[1] * sr, -unpitched[0] * sr + unpitched[1] * cr,
          unpitched[2]};
}

cv::Vec3d world_ray(const FloorCamera& camera, cv::Point2d pixel) {
  const cv::Point2d normalised =
      undistort(camera, {(pixel.x - camera.cx) / camera.fx, (pixel.y - camera.cy) / camera.fy});
  return to_world(camera, {normalised.x, normalised.y, 1.0});
}

}  // namespace

std::optional<FloorCamera> floor_camera_of(const monocle_frame& frame) {
  const monocle_camera* abi = frame.camera;
  if (abi == nullptr || !(abi->height_m > 0.0) || !(abi->fx > 0.0) || !(abi->fy > 0.0)) {
    return std::nullopt;
  }
  FloorCamera camera{.height_m = abi->height_m,
                     .fx = abi->fx,
                     .fy = abi->fy,
                     .cx = abi->cx,
                     .cy = abi->cy,
                     .k1 = abi->k1,
                     .k2 = abi->k2};
  if (frame.orientation_known != 0 && std::isfinite(frame.pitch_deg) &&
      std::isfinite(frame.roll_deg)) {
    camera.pitch_rad = frame.pitch_deg * kDegree;
    camera.roll_rad = frame.roll_deg * kDegree;
    camera.orientation_known = true;
  }
  return camera;
}

std::optional<cv::Point2d> floor_point_m(const FloorCamera& camera, cv::Point2d pixel) {
  const cv::Vec3d ray = world_ray(camera, pixel);
  // A ray at the horizon meets the floor at infinity; a tiny downward slope
  // is still a (far) floor point.
  if (!(ray[1] > 1e-9)) return std::nullopt;
  const double reach = camera.height_m / ray[1];
  return cv::Point2d(ray[0] * reach, ray[2] * reach);
}

double floor_distance_m(const FloorCamera& camera, cv::Point2d pixel) {
  const std::optional<cv::Point2d> point = floor_point_m(camera, pixel);
  if (!point.has_value() || point->y <= 0.0) return std::numeric_limits<double>::infinity();
  return point->y;
}

std::optional<cv::Point2d> project_floor_point(const FloorCamera& camera, cv::Point2d floor_xz) {
  const cv::Vec3d in_camera = to_camera(camera, {floor_xz.x, camera.height_m, floor_xz.y});
  if (!(in_camera[2] > 1e-9)) return std::nullopt;
  const cv::Point2d distorted =
      distort(camera, {in_camera[0] / in_camera[2], in_camera[1] / in_camera[2]});
  return cv::Point2d(camera.cx + camera.fx * distorted.x, camera.cy + camera.fy * distorted.y);
}

double floor_point_depth_m(const FloorCamera& camera, cv::Point2d floor_xz) {
  return to_camera(camera, {floor_xz.x, camera.height_m, floor_xz.y})[2];
}

double horizon_row(const FloorCamera& camera, double u) {
  // The horizon is where the world ray's downward component is zero. Along
  // column u (ignoring distortion) that component is linear in the row:
  // solve a*v + b = 0 from two rays.
  const double x = (u - camera.cx) / camera.fx;
  const double at_centre = to_world(camera, {x, 0.0, 1.0})[1];
  const double per_unit = to_world(camera, {x, 1.0, 1.0})[1] - at_centre;
  if (std::fabs(per_unit) < 1e-12) return at_centre > 0.0 ? -1e9 : 1e9;
  return camera.cy + camera.fy * (-at_centre / per_unit);
}

}  // namespace monocle::plugins::common
