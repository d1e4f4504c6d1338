#include "flow_scenes.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace monocle::test {
namespace {

cv::Mat render_similarity(const cv::Mat& texture, cv::Size frame_size, double magnification,
                          double rotation_deg, cv::Point2d texture_anchor,
                          cv::Point2d image_anchor) {
  // Maps texture_anchor to image_anchor, scaling and rotating about it.
  cv::Mat transform =
      cv::getRotationMatrix2D(cv::Point2f(texture_anchor), rotation_deg, magnification);
  transform.at<double>(0, 2) += image_anchor.x - texture_anchor.x;
  transform.at<double>(1, 2) += image_anchor.y - texture_anchor.y;
  cv::Mat frame;
  cv::warpAffine(texture, frame, transform, frame_size, cv::INTER_LINEAR, cv::BORDER_REFLECT_101);
  return frame;
}

cv::Point2d centre_of(cv::Size size) {
  return {size.width * 0.5, size.height * 0.5};
}

}  // namespace

cv::Mat natural_texture(cv::Size size, std::uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat accumulated(size, CV_32F, cv::Scalar(0.0));
  cv::Mat octave;
  cv::Mat upsampled;
  // Coarse octaves weigh more, like natural images' 1/f spectrum.
  struct Octave {
    int cell_px;
    double weight;
  };
  constexpr Octave kOctaves[] = {{64, 8.0}, {32, 4.0}, {16, 2.0}, {8, 1.0}, {4, 1.0}, {2, 0.7}};
  for (const auto [cell, weight] : kOctaves) {
    const cv::Size coarse(std::max(2, size.width / cell), std::max(2, size.height / cell));
    octave.create(coarse, CV_32F);
    rng.fill(octave, cv::RNG::UNIFORM, -1.0, 1.0);
    cv::resize(octave, upsampled, size, 0.0, 0.0, cv::INTER_CUBIC);
    accumulated += upsampled * weight;
  }
  cv::Mat texture;
  cv::normalize(accumulated, texture, 0.0, 255.0, cv::NORM_MINMAX, CV_8U);
  // Sharp-edged shapes give FAST real corners.
  const int shapes = size.area() / 2000;
  for (int i = 0; i < shapes; ++i) {
    const cv::Point corner(rng.uniform(0, size.width), rng.uniform(0, size.height));
    const cv::Size extent(rng.uniform(4, 24), rng.uniform(4, 24));
    cv::rectangle(texture, cv::Rect(corner, extent), cv::Scalar(rng.uniform(0, 256)), cv::FILLED);
  }
  cv::GaussianBlur(texture, texture, cv::Size(3, 3), 0.7);
  return texture;
}

std::vector<SceneFrame> approach_sequence(const ApproachSpec& spec) {
  const cv::Size texture_size(spec.frame_size.width + 200, spec.frame_size.height + 200);
  const cv::Mat texture = natural_texture(texture_size, spec.seed);
  const cv::Point2d image_foe = centre_of(spec.frame_size) + spec.foe_offset_px;
  const cv::Point2d texture_foe = centre_of(texture_size) + spec.foe_offset_px;
  std::vector<SceneFrame> frames;
  frames.reserve(static_cast<std::size_t>(spec.frames));
  for (int k = 0; k < spec.frames; ++k) {
    const double t = k / spec.fps;
    const double distance = spec.start_distance_m - spec.speed_m_s * t;
    const double magnification = spec.start_distance_m / distance;
    frames.push_back(
        {render_similarity(texture, spec.frame_size, magnification, 0.0, texture_foe, image_foe), t,
         distance / spec.speed_m_s});
  }
  return frames;
}

std::vector<SceneFrame> plain_wall_sequence(cv::Size frame_size, int frames, double fps,
                                            double noise_sigma, std::uint64_t seed) {
  cv::RNG rng(seed);
  std::vector<SceneFrame> sequence;
  sequence.reserve(static_cast<std::size_t>(frames));
  cv::Mat noise(frame_size, CV_32F);
  for (int k = 0; k < frames; ++k) {
    rng.fill(noise, cv::RNG::NORMAL, 0.0, noise_sigma);
    cv::Mat image;
    noise.convertTo(image, CV_8U, 1.0, 170.0);
    sequence.push_back({image, k / fps, std::numeric_limits<double>::infinity()});
  }
  return sequence;
}

std::vector<SceneFrame> pan_sequence(cv::Size frame_size, int frames, double fps,
                                     double px_per_frame, std::uint64_t seed) {
  const double travel = std::abs(px_per_frame) * frames;
  const cv::Size texture_size(frame_size.width + static_cast<int>(travel) + 64,
                              frame_size.height + 64);
  const cv::Mat texture = natural_texture(texture_size, seed);
  std::vector<SceneFrame> sequence;
  sequence.reserve(static_cast<std::size_t>(frames));
  const cv::Point2d start = centre_of(frame_size) + cv::Point2d(32.0, 32.0);
  for (int k = 0; k < frames; ++k) {
    const cv::Point2d anchor = start + cv::Point2d(px_per_frame * k, 0.0);
    sequence.push_back(
        {render_similarity(texture, frame_size, 1.0, 0.0, anchor, centre_of(frame_size)), k / fps,
         std::numeric_limits<double>::infinity()});
  }
  return sequence;
}

std::vector<SceneFrame> rotation_sequence(cv::Size frame_size, int frames, double fps,
                                          double degrees_per_frame, std::uint64_t seed) {
  const int side =
      static_cast<int>(std::ceil(std::hypot(frame_size.width, frame_size.height))) + 16;
  const cv::Size texture_size(side, side);
  const cv::Mat texture = natural_texture(texture_size, seed);
  std::vector<SceneFrame> sequence;
  sequence.reserve(static_cast<std::size_t>(frames));
  for (int k = 0; k < frames; ++k) {
    sequence.push_back({render_similarity(texture, frame_size, 1.0, degrees_per_frame * k,
                                          centre_of(texture_size), centre_of(frame_size)),
                        k / fps, std::numeric_limits<double>::infinity()});
  }
  return sequence;
}

}  // namespace monocle::test
