#include "surface_scenes.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace monocle::test {

namespace {

const cv::Size kSceneSize(kSceneWidth, kSceneHeight);

void add_sensor_noise(cv::Mat& image, double sigma, cv::RNG& rng) {
  cv::Mat noise(image.size(), CV_16SC3);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
  cv::Mat widened;
  image.convertTo(widened, CV_16SC3);
  widened += noise;
  widened.convertTo(image, CV_8UC3);
}

// Multiplies every pixel by 1 - strength * r^2, r = distance from the centre
// relative to the corner distance: lens vignetting or light falloff.
void darken_radially(cv::Mat& image, double strength, cv::Point2d centre) {
  const double corner = std::hypot(std::max(centre.x, image.cols - centre.x),
                                   std::max(centre.y, image.rows - centre.y));
  for (int y = 0; y < image.rows; ++y) {
    auto* row = image.ptr<cv::Vec3b>(y);
    for (int x = 0; x < image.cols; ++x) {
      const double r = std::hypot(x - centre.x, y - centre.y) / corner;
      row[x] = row[x] * (1.0 - strength * r * r);
    }
  }
}

cv::Scalar random_colour(cv::RNG& rng) {
  return {rng.uniform(0.0, 255.0), rng.uniform(0.0, 255.0), rng.uniform(0.0, 255.0)};
}

void draw_clutter(cv::Mat& image, int shapes, cv::RNG& rng) {
  image.setTo(random_colour(rng));
  for (int i = 0; i < shapes; ++i) {
    const cv::Point centre(rng.uniform(0, image.cols), rng.uniform(0, image.rows));
    const int size = rng.uniform(8, std::max(9, image.cols / 5));
    switch (rng.uniform(0, 3)) {
      case 0:
        cv::rectangle(image, centre, centre + cv::Point(size, size * 2 / 3), random_colour(rng),
                      cv::FILLED);
        break;
      case 1:
        cv::circle(image, centre, size / 2, random_colour(rng), cv::FILLED, cv::LINE_AA);
        break;
      default:
        cv::line(image, centre, centre + cv::Point(size, -size / 2), random_colour(rng),
                 rng.uniform(1, 4), cv::LINE_AA);
        break;
    }
  }
}

cv::Mat floor_texture(FloorStyle style, cv::Size size, cv::RNG& rng) {
  cv::Mat texture(size, CV_8UC3, cv::Scalar(150, 160, 170));
  if (style == FloorStyle::kCarpet) {
    cv::Mat grain(size, CV_32FC1);
    rng.fill(grain, cv::RNG::NORMAL, 0.0, 1.0);
    cv::GaussianBlur(grain, grain, cv::Size(), 1.5);
    cv::normalize(grain, grain, -40.0, 40.0, cv::NORM_MINMAX);
    cv::Mat grain8;
    grain.convertTo(grain8, CV_8UC1, 1.0, 140.0);
    cv::Mat channels[] = {grain8 - 10, grain8, grain8 + 10};
    cv::merge(channels, 3, texture);
  } else if (style == FloorStyle::kTiles) {
    constexpr int kTile = 48;
    for (int y = 0; y < size.height; y += kTile) {
      for (int x = 0; x < size.width; x += kTile) {
        const double shade = rng.uniform(-12.0, 12.0);
        cv::rectangle(texture, cv::Rect(x, y, kTile, kTile),
                      cv::Scalar(175 + shade, 180 + shade, 185 + shade), cv::FILLED);
      }
    }
    for (int v = 0; v < std::max(size.width, size.height); v += kTile) {
      cv::line(texture, {v, 0}, {v, size.height}, cv::Scalar(90, 90, 95), 3);
      cv::line(texture, {0, v}, {size.width, v}, cv::Scalar(90, 90, 95), 3);
    }
  }
  return texture;
}

// A box lying on the floor ahead: a front face and a lighter top face, both
// darker and smoother than any floor style. Returns its bounding box.
cv::Rect draw_box_on_floor(cv::Mat& image, cv::RNG& rng) {
  const int width = image.cols / 5;
  const int front_height = image.rows / 8;
  const int top_depth = image.rows / 10;
  const int left = image.cols / 2 - width / 2 + rng.uniform(-image.cols / 10, image.cols / 10);
  const int front_top = image.rows * 2 / 5;
  const int shear = width / 6;
  const std::array<cv::Point, 4> front{
      cv::Point(left, front_top), cv::Point(left + width, front_top),
      cv::Point(left + width, front_top + front_height), cv::Point(left, front_top + front_height)};
  const std::array<cv::Point, 4> top{cv::Point(left + shear, front_top - top_depth),
                                     cv::Point(left + width + shear, front_top - top_depth),
                                     cv::Point(left + width, front_top),
                                     cv::Point(left, front_top)};
  cv::fillConvexPoly(image, front.data(), 4, cv::Scalar(120, 50, 40), cv::LINE_AA);
  cv::fillConvexPoly(image, top.data(), 4, cv::Scalar(150, 75, 60), cv::LINE_AA);
  std::vector<cv::Point> corners(front.begin(), front.end());
  corners.insert(corners.end(), top.begin(), top.end());
  return cv::boundingRect(corners);
}

}  // namespace

cv::Mat plain_wall(uint8_t level, double noise_sigma, double vignetting, uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat wall(kSceneSize, CV_8UC3, cv::Scalar(level, level, level));
  darken_radially(wall, vignetting, {kSceneWidth / 2.0, kSceneHeight / 2.0});
  add_sensor_noise(wall, noise_sigma, rng);
  return wall;
}

cv::Mat textured_scene(uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat scene(kSceneSize, CV_8UC3);
  draw_clutter(scene, 400, rng);
  add_sensor_noise(scene, 3.0, rng);
  return scene;
}

cv::Mat wall_with_side_clutter(double clutter_share, uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat scene = plain_wall(185, 3.0, 0.1, seed);
  const int side = static_cast<int>(std::lround(kSceneWidth * clutter_share));
  for (const cv::Rect band :
       {cv::Rect(0, 0, side, kSceneHeight), cv::Rect(kSceneWidth - side, 0, side, kSceneHeight)}) {
    cv::Mat view = scene(band);
    draw_clutter(view, 600, rng);
  }
  return scene;
}

FloorScene floor_from_above(double pitch_deg, FloorStyle style, bool with_object, uint64_t seed) {
  cv::RNG rng(seed);
  const cv::Size texture_size(kSceneWidth * 2, kSceneHeight * 2);
  const cv::Mat texture = floor_texture(style, texture_size, rng);

  // Perspective of a tilted camera: the far (top) edge of the view covers a
  // wider strip of floor than the near edge, so it appears compressed.
  const double tilt = std::cos(std::clamp(-pitch_deg, 0.0, 90.0) * std::numbers::pi / 180.0);
  const double near_half = texture_size.width * 0.25;
  const double far_half = near_half * (1.0 + 1.2 * tilt);
  const double mid = texture_size.width / 2.0;
  // The texture's middle row (its height is even).
  const float near_row = static_cast<float>(texture_size.height) / 2.0F;
  const std::array<cv::Point2f, 4> floor_quad{
      cv::Point2f(static_cast<float>(mid - far_half), 0.0F),
      cv::Point2f(static_cast<float>(mid + far_half), 0.0F),
      cv::Point2f(static_cast<float>(mid + near_half), near_row),
      cv::Point2f(static_cast<float>(mid - near_half), near_row)};
  const std::array<cv::Point2f, 4> image_quad{
      cv::Point2f(0.0F, 0.0F), cv::Point2f(kSceneWidth, 0.0F),
      cv::Point2f(kSceneWidth, kSceneHeight), cv::Point2f(0.0F, kSceneHeight)};
  const cv::Mat homography = cv::getPerspectiveTransform(floor_quad.data(), image_quad.data());
  FloorScene scene;
  cv::warpPerspective(texture, scene.image, homography, kSceneSize, cv::INTER_AREA,
                      cv::BORDER_REFLECT);
  if (with_object) scene.object = draw_box_on_floor(scene.image, rng);
  // Light from a lamp above the near floor: falls off towards the far edge.
  darken_radially(scene.image, 0.15, {kSceneWidth / 2.0, kSceneHeight * 0.8});
  add_sensor_noise(scene.image, 3.0, rng);
  return scene;
}

cv::Mat wall_above_textured_floor(double contact_row, uint8_t level, uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat image(kSceneSize, CV_8UC3, cv::Scalar::all(level));
  darken_radially(image, 0.1, {kSceneWidth / 2.0, kSceneHeight / 2.0});
  const cv::Mat floor = floor_texture(FloorStyle::kCarpet, kSceneSize, rng);
  // Antialiased foot: the row holding the edge mixes wall and floor by the
  // share of the pixel below the edge.
  const int first = std::clamp(static_cast<int>(std::floor(contact_row)), 0, kSceneHeight);
  for (int y = first; y < kSceneHeight; ++y) {
    const double floor_share = std::clamp(y + 1.0 - contact_row, 0.0, 1.0);
    cv::addWeighted(floor.row(y), floor_share, image.row(y), 1.0 - floor_share, 0.0, image.row(y));
  }
  add_sensor_noise(image, 3.0, rng);
  return image;
}

cv::Mat hazy_foliage(uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat leaves(kSceneSize, CV_32FC1, cv::Scalar(0.0));
  // Overlapping leaf-sized ellipses, each a little lighter or darker.
  for (int i = 0; i < 2500; ++i) {
    const cv::Point centre(rng.uniform(0, kSceneWidth), rng.uniform(0, kSceneHeight));
    const cv::Size axes(rng.uniform(4, 12), rng.uniform(2, 6));
    cv::ellipse(leaves, centre, axes, rng.uniform(0.0, 180.0), 0.0, 360.0,
                cv::Scalar(rng.uniform(-1.0, 1.0)), cv::FILLED, cv::LINE_AA);
  }
  cv::GaussianBlur(leaves, leaves, cv::Size(), 0.8);
  // Haze: the leaves span only about +-12 gray levels around a light green-gray.
  cv::Mat gray;
  leaves.convertTo(gray, CV_8UC1, 12.0, 130.0);
  const cv::Mat channels[] = {gray - 15, gray, gray - 5};
  cv::Mat image;
  cv::merge(channels, 3, image);
  add_sensor_noise(image, 2.0, rng);
  return image;
}

}  // namespace monocle::test
