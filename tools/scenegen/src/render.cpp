#include "monocle/scenegen/render.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace monocle::scene {
namespace {

constexpr double kNear = 0.01;

double radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

// Integer hash -> [0, 1): the lattice values of the value noise.
double hash01(int64_t x, int64_t y, uint32_t seed) {
  uint64_t h = static_cast<uint64_t>(x) * 0x9E3779B97F4A7C15ULL ^
               static_cast<uint64_t>(y) * 0xC2B2AE3D27D4EB4FULL ^
               (static_cast<uint64_t>(seed) + 0x165667B19E3779F9ULL) * 0x27D4EB2F165667C5ULL;
  h ^= h >> 31;
  h *= 0xD6E8FEB86659FD93ULL;
  h ^= h >> 32;
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

double value_noise(double x, double y, uint32_t seed) {
  const double fx = std::floor(x);
  const double fy = std::floor(y);
  const auto ix = static_cast<int64_t>(fx);
  const auto iy = static_cast<int64_t>(fy);
  const double tx = x - fx;
  const double ty = y - fy;
  const double sx = tx * tx * (3.0 - 2.0 * tx);
  const double sy = ty * ty * (3.0 - 2.0 * ty);
  const double top = hash01(ix, iy, seed) * (1 - sx) + hash01(ix + 1, iy, seed) * sx;
  const double bottom = hash01(ix, iy + 1, seed) * (1 - sx) + hash01(ix + 1, iy + 1, seed) * sx;
  return top * (1 - sy) + bottom * sy;
}

double fractal_noise(double x, double y, uint32_t seed) {
  double sum = 0.0;
  double amplitude = 0.5;
  double norm = 0.0;
  for (int octave = 0; octave < 4; ++octave) {
    sum += amplitude * value_noise(x, y, seed + static_cast<uint32_t>(octave) * 101U);
    norm += amplitude;
    x *= 2.0;
    y *= 2.0;
    amplitude *= 0.5;
  }
  return sum / norm;
}

Vec3 hue_to_bgr(double hue, double saturation, double value) {
  const double h = std::fmod(hue, 1.0) * 6.0;
  const double c = value * saturation;
  const double x = c * (1.0 - std::abs(std::fmod(h, 2.0) - 1.0));
  const double m = value - c;
  double r = 0;
  double g = 0;
  double b = 0;
  if (h < 1) {
    r = c;
    g = x;
  } else if (h < 2) {
    r = x;
    g = c;
  } else if (h < 3) {
    g = c;
    b = x;
  } else if (h < 4) {
    g = x;
    b = c;
  } else if (h < 5) {
    r = x;
    b = c;
  } else {
    r = c;
    b = x;
  }
  return Vec3(b + m, g + m, r + m) * 255.0;
}

// Leaf orientations over half a turn (a table: sin/cos per leaf are costly).
const std::array<std::pair<double, double>, 64> kLeafAngles = [] {
  std::array<std::pair<double, double>, 64> table{};
  for (size_t i = 0; i < table.size(); ++i) {
    const double angle = std::numbers::pi * static_cast<double>(i) / table.size();
    table[i] = {std::cos(angle), std::sin(angle)};
  }
  return table;
}();

// Jittered elliptic leaves, one per cell of `scale`, each with its own angle
// and tone; the nearest of the four nearest cells' leaves covers the point,
// the gaps between leaves are shade. Then veiled towards `b` by `haze`.
Vec3 foliage(const Texture& t, double s, double q) {
  const double gs = s / t.scale;
  const double gq = q / t.scale;
  const double fs = std::floor(gs);
  const double fq = std::floor(gq);
  const auto i0 = static_cast<int64_t>(gs - fs < 0.5 ? fs - 1 : fs);
  const auto j0 = static_cast<int64_t>(gq - fq < 0.5 ? fq - 1 : fq);
  double best = 1.0;
  int64_t leaf_i = 0;
  int64_t leaf_j = 0;
  double leaf_across = 0.0;
  for (int64_t i = i0; i <= i0 + 1; ++i) {
    for (int64_t j = j0; j <= j0 + 1; ++j) {
      const double dx = gs - (static_cast<double>(i) + hash01(i, j, t.seed));
      const double dy = gq - (static_cast<double>(j) + hash01(i, j, t.seed + 1U));
      const auto& [cosine, sine] =
          kLeafAngles[static_cast<size_t>(hash01(i, j, t.seed + 2U) * kLeafAngles.size())];
      const double along = dx * cosine + dy * sine;
      const double across = -dx * sine + dy * cosine;
      const double e = (along * along) / 0.56 + (across * across) / 0.12;
      if (e < best) {
        best = e;
        leaf_i = i;
        leaf_j = j;
        leaf_across = across;
      }
    }
  }
  Vec3 colour;
  if (best >= 1.0) {
    colour = t.a * (1.0 - 1.5 * t.contrast);  // shade between the leaves
  } else {
    const double tone = 1.0 + 2.0 * t.contrast * (hash01(leaf_i, leaf_j, t.seed + 3U) - 0.5);
    colour = t.a * tone;
    colour[1] *= 1.0 + t.contrast * (hash01(leaf_i, leaf_j, t.seed + 4U) - 0.5);
    if (std::abs(leaf_across) < 0.03) colour *= 1.0 - 0.5 * t.contrast;  // the midrib
  }
  return colour * (1.0 - t.haze) + t.b * t.haze;
}

Vec3 sample(const Texture& t, double s, double q) {
  switch (t.pattern) {
    case Pattern::plain:
      return t.a;
    case Pattern::checker: {
      const auto parity = static_cast<int64_t>(std::floor(s / t.scale) + std::floor(q / t.scale));
      return (parity % 2 == 0) ? t.a : t.b;
    }
    case Pattern::colour_blobs: {
      const double hue = fractal_noise(s / t.scale, q / t.scale, t.seed);
      const double value =
          0.45 + 0.55 * value_noise(s / (0.3 * t.scale), q / (0.3 * t.scale), t.seed + 7U);
      // A fine dark grid gives corners to track even where hues are smooth.
      const double fine = 0.25 * t.scale;
      const bool line =
          std::fmod(std::abs(s), fine) < 0.12 * fine || std::fmod(std::abs(q), fine) < 0.12 * fine;
      return hue_to_bgr(hue * 2.0, 0.85, line ? 0.25 * value : value);
    }
    case Pattern::speckle: {
      const double n = fractal_noise(s / t.scale, q / t.scale, t.seed);
      return t.a * (1.0 + t.contrast * 2.0 * (n - 0.5));
    }
    case Pattern::bricks: {
      const double row = std::floor(q / t.scale);
      const double offset = std::fmod(row, 2.0) == 0.0 ? 0.0 : t.scale;
      const double column = std::floor((s + offset) / (2.0 * t.scale));
      const double in_row = q - row * t.scale;
      const double in_column = s + offset - column * 2.0 * t.scale;
      if (in_row < 0.1 * t.scale || in_column < 0.1 * t.scale) return t.b;
      const double tone =
          1.0 + t.contrast *
                    (hash01(static_cast<int64_t>(column), static_cast<int64_t>(row), t.seed) - 0.5);
      return t.a * tone;
    }
    case Pattern::foliage:
      return foliage(t, s, q);
  }
  return t.a;
}

}  // namespace

void add_box(Scene& scene, const Vec3& low, const Vec3& high, const Texture& texture) {
  const Vec3 size = high - low;
  const Vec3 dx(size[0], 0, 0);
  const Vec3 dy(0, size[1], 0);
  const Vec3 dz(0, 0, size[2]);
  scene.quads.push_back({low, dx, dy, texture, false});       // front (z = low)
  scene.quads.push_back({low + dz, dx, dy, texture, false});  // back
  scene.quads.push_back({low, dz, dy, texture, false});       // left
  scene.quads.push_back({low + dx, dz, dy, texture, false});  // right
  scene.quads.push_back({low + dy, dx, dz, texture, false});  // top
  scene.quads.push_back({low, dx, dz, texture, false});       // bottom
}

double Camera::focal_px() const {
  return 0.5 * width / std::tan(radians(horizontal_fov_deg) / 2.0);
}

Vec3 forward_of(const Pose& pose) {
  const double yaw = radians(pose.yaw_deg);
  const double pitch = radians(pose.pitch_deg);
  return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch)};
}

RenderedView render(const Scene& scene, const Camera& camera, const Pose& pose) {
  RenderedView view;
  view.image.create(camera.height, camera.width, CV_8UC3);
  view.depth.create(camera.height, camera.width, CV_32F);
  view.floor.create(camera.height, camera.width, CV_8U);
  view.points.create(camera.height, camera.width, CV_32FC3);
  const Vec3 forward = forward_of(pose);
  const double yaw = radians(pose.yaw_deg);
  const Vec3 right(std::cos(yaw), 0.0, -std::sin(yaw));
  const Vec3 up = forward.cross(right);
  const double focal = camera.focal_px();
  const double cx = 0.5 * camera.width;
  const double cy = 0.5 * camera.height;
  const Vec3 light = cv::normalize(scene.light);
  const double corner2 = cx * cx + cy * cy;

  // The ray of pixel (a, b) is forward + a right - b up, so for each quad the
  // plane's denominator and the hit's (u, v) are linear in a and b (times the
  // ray parameter): their coefficients are set once per frame, the b terms
  // once per row.
  struct Prepared {
    double num;    // normal . (origin - camera)
    double den_f;  // normal . forward
    double den_a;  // normal . right
    double den_b;  // -normal . up
    cv::Vec4d u;   // (origin-relative camera . u, . forward, . right, -. up) / |u|^2
    cv::Vec4d v;   // the same for v
    double u_len;
    double v_len;
    double shade;
    double den_row = 0;  // per row: den_f + b den_b
    double u_row = 0;
    double v_row = 0;
  };
  std::vector<Prepared> prepared;
  prepared.reserve(scene.quads.size());
  for (const Quad& quad : scene.quads) {
    const Vec3 normal = cv::normalize(quad.u.cross(quad.v));
    const double u2 = quad.u.dot(quad.u);
    const double v2 = quad.v.dot(quad.v);
    const Vec3 rel = pose.position - quad.origin;
    Prepared p{};
    p.num = normal.dot(quad.origin - pose.position);
    p.den_f = normal.dot(forward);
    p.den_a = normal.dot(right);
    p.den_b = -normal.dot(up);
    p.u = cv::Vec4d(rel.dot(quad.u), quad.u.dot(forward), quad.u.dot(right), -quad.u.dot(up)) / u2;
    p.v = cv::Vec4d(rel.dot(quad.v), quad.v.dot(forward), quad.v.dot(right), -quad.v.dot(up)) / v2;
    p.u_len = std::sqrt(u2);
    p.v_len = std::sqrt(v2);
    p.shade = 0.6 + 0.4 * std::abs(normal.dot(light));
    prepared.push_back(p);
  }
  const size_t quads = prepared.size();
  for (int py = 0; py < camera.height; ++py) {
    auto* colour = view.image.ptr<cv::Vec3b>(py);
    auto* depth = view.depth.ptr<float>(py);
    auto* floor = view.floor.ptr<uint8_t>(py);
    auto* points = view.points.ptr<cv::Vec3f>(py);
    const double b = (py + 0.5 - cy) / focal;
    for (Prepared& p : prepared) {
      p.den_row = p.den_f + b * p.den_b;
      p.u_row = p.u[1] + b * p.u[3];
      p.v_row = p.v[1] + b * p.v[3];
    }
    for (int px = 0; px < camera.width; ++px) {
      const double a = (px + 0.5 - cx) / focal;
      // Forward component 1: the ray parameter is the camera depth.
      double best = std::numeric_limits<double>::infinity();
      size_t hit = quads;
      double hit_u = 0;
      double hit_v = 0;
      for (size_t i = 0; i < quads; ++i) {
        const Prepared& p = prepared[i];
        const double denominator = p.den_row + a * p.den_a;
        if (std::abs(denominator) < 1e-12) continue;
        const double t = p.num / denominator;
        if (t < kNear || t >= best) continue;
        const double u = p.u[0] + t * (p.u_row + a * p.u[2]);
        if (u < 0.0 || u > 1.0) continue;
        const double v = p.v[0] + t * (p.v_row + a * p.v[2]);
        if (v < 0.0 || v > 1.0) continue;
        best = t;
        hit = i;
        hit_u = u;
        hit_v = v;
      }
      const Vec3 ray = forward + a * right - b * up;
      if (hit == quads) {
        colour[px] = cv::Vec3b(235, 225, 215);  // a far, pale sky or ceiling
        depth[px] = std::numeric_limits<float>::infinity();
        floor[px] = 0;
        const Vec3 far = pose.position + 1000.0 * cv::normalize(ray);
        points[px] = cv::Vec3f(static_cast<float>(far[0]), static_cast<float>(far[1]),
                               static_cast<float>(far[2]));
        continue;
      }
      const Quad& quad = scene.quads[hit];
      const double dx = px + 0.5 - cx;
      const double dy = py + 0.5 - cy;
      const double vignette = 1.0 - 0.18 * (dx * dx + dy * dy) / corner2;
      const Vec3 c =
          sample(quad.texture, hit_u * prepared[hit].u_len, hit_v * prepared[hit].v_len) *
          (prepared[hit].shade * vignette);
      colour[px] = cv::Vec3b(cv::saturate_cast<uint8_t>(c[0]), cv::saturate_cast<uint8_t>(c[1]),
                             cv::saturate_cast<uint8_t>(c[2]));
      depth[px] = static_cast<float>(best);
      floor[px] = quad.floor ? 1 : 0;
      const Vec3 point = pose.position + best * ray;
      points[px] = cv::Vec3f(static_cast<float>(point[0]), static_cast<float>(point[1]),
                             static_cast<float>(point[2]));
    }
  }
  return view;
}

cv::Mat motion_blur(const RenderedView& view, const Camera& camera,
                    const std::vector<Pose>& shutter_poses) {
  if (shutter_poses.empty()) return view.image.clone();
  const double focal = camera.focal_px();
  const double cx = 0.5 * camera.width;
  const double cy = 0.5 * camera.height;
  cv::Mat source;
  view.image.convertTo(source, CV_32FC3);
  cv::Mat sum(source.size(), CV_32FC3, cv::Scalar::all(0.0));
  cv::Mat map_x(source.size(), CV_32F);
  cv::Mat map_y(source.size(), CV_32F);
  cv::Mat sampled;
  for (const Pose& pose : shutter_poses) {
    const Vec3 forward = forward_of(pose);
    const double yaw = radians(pose.yaw_deg);
    const Vec3 right(std::cos(yaw), 0.0, -std::sin(yaw));
    const Vec3 up = forward.cross(right);
    for (int py = 0; py < source.rows; ++py) {
      const auto* points = view.points.ptr<cv::Vec3f>(py);
      auto* mx = map_x.ptr<float>(py);
      auto* my = map_y.ptr<float>(py);
      for (int px = 0; px < source.cols; ++px) {
        const Vec3 d = Vec3(points[px][0], points[px][1], points[px][2]) - pose.position;
        const double z = d.dot(forward);
        double qx = px + 0.5;
        double qy = py + 0.5;
        if (z > kNear) {
          qx = cx + focal * d.dot(right) / z;
          qy = cy - focal * d.dot(up) / z;
        }
        // At this instant pixel p sees about what the centre image shows at
        // p minus the point's displacement.
        mx[px] = static_cast<float>(2.0 * px + 0.5 - qx);
        my[px] = static_cast<float>(2.0 * py + 0.5 - qy);
      }
    }
    cv::remap(source, sampled, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    sum += sampled;
  }
  cv::Mat out;
  sum.convertTo(out, CV_8UC3, 1.0 / static_cast<double>(shutter_poses.size()));
  return out;
}

}  // namespace monocle::scene
