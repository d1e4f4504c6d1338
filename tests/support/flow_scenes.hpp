// Synthetic image sequences with known motion, for testing flow-based agents:
// a plain wall, a textured plane approaching at a known speed (focus of
// expansion optionally off centre), a sideways pan and an in-plane rotation.
#ifndef MONOCLE_TESTS_FLOW_SCENES_HPP
#define MONOCLE_TESTS_FLOW_SCENES_HPP

#include <opencv2/core.hpp>

#include <cstdint>
#include <limits>
#include <vector>

namespace monocle::test {

struct SceneFrame {
  cv::Mat image;  // GRAY8
  double timestamp_s = 0.0;
  // Time to contact with the scene at this frame; infinite when nothing approaches.
  double true_ttc_s = std::numeric_limits<double>::infinity();
};

// A natural-looking random texture: blobs and edges at several scales (sum of
// upsampled noise octaves plus random rectangles), so FAST finds corners and
// LK stays well conditioned when the texture is magnified.
cv::Mat natural_texture(cv::Size size, std::uint64_t seed);

struct ApproachSpec {
  cv::Size frame_size{320, 240};
  double start_distance_m = 3.0;
  double speed_m_s = 1.0;
  double fps = 30.0;
  int frames = 60;
  // Where the camera is heading, relative to the image centre (px).
  cv::Point2d foe_offset_px{0.0, 0.0};
  std::uint64_t seed = 1;
};

// A fronto-parallel textured plane the camera moves towards: frame k shows the
// texture magnified by start_distance / Z_k about the focus of expansion.
std::vector<SceneFrame> approach_sequence(const ApproachSpec& spec);

// A uniform wall filling the view, with fresh faint pixel noise every frame.
std::vector<SceneFrame> plain_wall_sequence(cv::Size frame_size, int frames, double fps,
                                            double noise_sigma, std::uint64_t seed);

// The camera pans sideways over a distant textured scene: pure translation.
std::vector<SceneFrame> pan_sequence(cv::Size frame_size, int frames, double fps,
                                     double px_per_frame, std::uint64_t seed);

// The camera rolls about its optical axis: the image rotates about its centre.
std::vector<SceneFrame> rotation_sequence(cv::Size frame_size, int frames, double fps,
                                          double degrees_per_frame, std::uint64_t seed);

}  // namespace monocle::test

#endif
