// Small synthetic views for the appearance_distance unit tests: a textured
// square on a plain background whose side grows as the distance shrinks,
// the crudest "nearer looks bigger" there is. Header-only.
#ifndef MONOCLE_TESTS_APPEARANCE_DISTANCE_SYNTHETIC_VIEWS_HPP
#define MONOCLE_TESTS_APPEARANCE_DISTANCE_SYNTHETIC_VIEWS_HPP

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace monocle::test {

inline cv::Mat box_view(double distance_m, int seed = 1) {
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(90, 110, 120));
  const int side = std::clamp(static_cast<int>(240.0 / distance_m), 8, 240);
  const cv::Rect box((320 - side) / 2, (240 - side) / 2, side, side);
  cv::Mat texture(side, side, CV_8UC3);
  cv::RNG rng(static_cast<uint64_t>(seed));
  rng.fill(texture, cv::RNG::UNIFORM, cv::Scalar(0, 0, 0), cv::Scalar(255, 80, 80));
  texture.copyTo(image(box));
  return image;
}

}  // namespace monocle::test

#endif
