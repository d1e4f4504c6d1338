#include "floor_plane_scene.hpp"

#include <monocle/plugins/common/floor_geometry.hpp>

#include <opencv2/imgproc.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace monocle::test {

namespace {

using plugins::common::FloorCamera;

// Smooth value noise on a lattice of `cell` metres (bilinear between
// hashed lattice values), 0..1.
double lattice_value(int64_t x, int64_t y, uint64_t seed) {
  uint64_t h = static_cast<uint64_t>(x) * 0x9E3779B97F4A7C15ULL ^
               static_cast<uint64_t>(y) * 0xC2B2AE3D27D4EB4FULL ^ seed * 0x165667B19E3779F9ULL;
  h ^= h >> 29;
  h *= 0xBF58476D1CE4E5B9ULL;
  h ^= h >> 32;
  return static_cast<double>(h & 0xFFFF) / 65535.0;
}

double value_noise(double x, double y, double cell, uint64_t seed) {
  const double gx = x / cell;
  const double gy = y / cell;
  const auto x0 = static_cast<int64_t>(std::floor(gx));
  const auto y0 = static_cast<int64_t>(std::floor(gy));
  const double fx = gx - static_cast<double>(x0);
  const double fy = gy - static_cast<double>(y0);
  const double top = lattice_value(x0, y0, seed) * (1 - fx) + lattice_value(x0 + 1, y0, seed) * fx;
  const double bottom =
      lattice_value(x0, y0 + 1, seed) * (1 - fx) + lattice_value(x0 + 1, y0 + 1, seed) * fx;
  return top * (1 - fy) + bottom * fy;
}

FloorCamera floor_camera(const monocle_camera& abi, double pitch_deg) {
  FloorCamera camera;
  camera.height_m = abi.height_m;
  camera.fx = abi.fx;
  camera.fy = abi.fy;
  camera.cx = abi.cx;
  camera.cy = abi.cy;
  camera.pitch_rad = pitch_deg * std::numbers::pi / 180.0;
  camera.orientation_known = true;
  return camera;
}

// A point `above_m` over the floor point (x, z) is seen where a camera
// `above_m` lower sees that floor point.
std::optional<cv::Point2d> project(const FloorCamera& camera, double x, double z, double above_m) {
  FloorCamera lowered = camera;
  lowered.height_m = camera.height_m - above_m;
  return plugins::common::project_floor_point(lowered, {x, z});
}

void fill_face(cv::Mat& image, const FloorCamera& camera, const std::array<cv::Vec3d, 4>& corners,
               const cv::Scalar& colour, double scale) {
  std::vector<cv::Point> polygon;
  for (const cv::Vec3d& corner : corners) {
    const auto pixel = project(camera, corner[0], corner[1], corner[2]);
    if (!pixel.has_value()) return;
    polygon.emplace_back(static_cast<int>(std::lround(pixel->x * scale)),
                         static_cast<int>(std::lround(pixel->y * scale)));
  }
  cv::fillConvexPoly(image, polygon, colour, cv::LINE_AA);
}

// Mottles the box's front face (the plane Z = front_m): each pixel inside
// the face gets the value noise of the face point its ray meets, so the face
// moves as a surface would. Rays as floor_geometry.cpp builds them (pitch
// about the camera's x axis, no roll).
void texture_front_face(cv::Mat& image, const FloorCamera& camera, const cv::Mat& face_mask,
                        double front_m, double scale, uint64_t seed) {
  const double down = -camera.pitch_rad;
  const double cp = std::cos(down);
  const double sp = std::sin(down);
  for (int y = 0; y < image.rows; ++y) {
    const auto* inside = face_mask.ptr<uint8_t>(y);
    auto* row = image.ptr<cv::Vec3b>(y);
    for (int x = 0; x < image.cols; ++x) {
      if (inside[x] == 0) continue;
      const double rx = ((x + 0.5) / scale - camera.cx) / camera.fx;
      const double ry = ((y + 0.5) / scale - camera.cy) / camera.fy;
      const double world_y = ry * cp + sp;
      const double world_z = -ry * sp + cp;
      if (!(world_z > 1e-9)) continue;
      const double reach = front_m / world_z;
      const double shade = 0.45 + 0.55 * value_noise(rx * reach, world_y * reach, 0.05, seed + 29);
      row[x] = cv::Vec3b(cv::saturate_cast<uint8_t>(row[x][0] * shade),
                         cv::saturate_cast<uint8_t>(row[x][1] * shade),
                         cv::saturate_cast<uint8_t>(row[x][2] * shade));
    }
  }
}

}  // namespace

monocle_camera camera_for(cv::Size size, double height_m, double hfov_deg) {
  monocle_camera camera{};
  camera.struct_size = sizeof(camera);
  camera.height_m = height_m;
  camera.fx = 0.5 * size.width / std::tan(0.5 * hfov_deg * std::numbers::pi / 180.0);
  camera.fy = camera.fx;
  camera.cx = 0.5 * size.width;
  camera.cy = 0.5 * size.height;
  return camera;
}

cv::Mat floor_plane_scene(const monocle_camera& camera, cv::Size size, double pitch_deg,
                          const std::optional<BoxOnFloor>& box, uint64_t seed, double travel_m) {
  // Rendered at twice the size and area-averaged down: the far floor then
  // blurs as a real camera's would instead of aliasing.
  constexpr int kSupersample = 2;
  const FloorCamera pitched = floor_camera(camera, pitch_deg);
  cv::Mat large(size.height * kSupersample, size.width * kSupersample, CV_8UC3);
  for (int y = 0; y < large.rows; ++y) {
    auto* row = large.ptr<cv::Vec3b>(y);
    for (int x = 0; x < large.cols; ++x) {
      const cv::Point2d pixel((x + 0.5) / kSupersample, (y + 0.5) / kSupersample);
      const auto floor = plugins::common::floor_point_m(pitched, pixel);
      if (!floor.has_value() || floor->y > 60.0) {
        // A far, plain blue-gray wall beyond the floor.
        const double v = 150.0 + 10.0 * value_noise(pixel.x, pixel.y, 7.0, seed + 1);
        row[x] = cv::Vec3b(cv::saturate_cast<uint8_t>(v + 25), cv::saturate_cast<uint8_t>(v),
                           cv::saturate_cast<uint8_t>(v - 20));
        continue;
      }
      const double along = floor->y + travel_m;
      const double coarse = value_noise(floor->x, along, 0.12, seed);
      const double fine = value_noise(floor->x, along, 0.03, seed + 7);
      const double v = 70.0 + 90.0 * coarse + 40.0 * fine;
      row[x] = cv::Vec3b(cv::saturate_cast<uint8_t>(v), cv::saturate_cast<uint8_t>(v + 2),
                         cv::saturate_cast<uint8_t>(v + 4));
    }
  }
  if (box.has_value()) {
    const double left = box->lateral_m - 0.5 * box->width_m;
    const double right = box->lateral_m + 0.5 * box->width_m;
    const double front = box->distance_m;
    const double back = box->distance_m + box->depth_m;
    const double top = box->height_m;
    const double scale = kSupersample;
    // Top face first (seen from above), then the front face over it.
    fill_face(large, pitched,
              {cv::Vec3d(left, front, top), cv::Vec3d(right, front, top),
               cv::Vec3d(right, back, top), cv::Vec3d(left, back, top)},
              cv::Scalar(60, 150, 235), scale);
    const std::array<cv::Vec3d, 4> front_face{
        cv::Vec3d(left, front, 0.0), cv::Vec3d(right, front, 0.0), cv::Vec3d(right, front, top),
        cv::Vec3d(left, front, top)};
    fill_face(large, pitched, front_face, cv::Scalar(30, 110, 220), scale);
    if (box->textured) {
      cv::Mat face_mask = cv::Mat::zeros(large.size(), CV_8UC1);
      fill_face(face_mask, pitched, front_face, cv::Scalar(255), scale);
      texture_front_face(large, pitched, face_mask, front, scale, seed);
    }
  }
  cv::Mat image;
  cv::resize(large, image, size, 0.0, 0.0, cv::INTER_AREA);
  cv::Mat noise(image.size(), CV_16SC3);
  cv::RNG(seed + 13).fill(noise, cv::RNG::NORMAL, 0.0, 2.0);
  cv::Mat noisy;
  image.convertTo(noisy, CV_16SC3);
  noisy += noise;
  noisy.convertTo(image, CV_8UC3);
  return image;
}

}  // namespace monocle::test
