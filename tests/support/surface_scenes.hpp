// Synthetic scenes for the surface-appearance agents (appearance_variation,
// floor_detection), and agent parameters built from declared defaults.
// Every generator is deterministic for a given seed.
#ifndef MONOCLE_TESTS_SURFACE_SCENES_HPP
#define MONOCLE_TESTS_SURFACE_SCENES_HPP

#include <monocle/agent_abi.h>
#include <monocle/sdk/agent_plugin.hpp>

#include "default_params.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace monocle::test {

inline constexpr int kSceneWidth = 640;
inline constexpr int kSceneHeight = 480;

// A plain painted wall filling the view: one gray `level`, darkened towards
// the corners by `vignetting` (0.2 = corners 20 % darker), plus Gaussian
// sensor noise of `noise_sigma` gray levels. BGR.
cv::Mat plain_wall(uint8_t level, double noise_sigma, double vignetting, uint64_t seed);

// A cluttered, feature-rich view: overlapping shapes of random colours and
// sizes, lines and fine texture, plus sensor noise. BGR.
cv::Mat textured_scene(uint64_t seed);

// A plain wall ahead whose left and right `clutter_share` of the width is
// textured (shelves, posters): the whole frame varies, the centre does not.
cv::Mat wall_with_side_clutter(double clutter_share, uint64_t seed);

// A plain wall (gray `level`, sensor noise, slight vignetting) standing on a
// textured floor: rows above `contact_row` (source pixels, continuous
// coordinates) are wall, rows below are carpet-like floor. The caller puts
// the row where its camera sees the wall's foot. BGR.
cv::Mat wall_above_textured_floor(double contact_row, uint8_t level, uint64_t seed);

// Foliage-like low-contrast texture filling the view: leaf-sized blobs a few
// gray levels apart over a hazy mid-gray, so that the histogram is narrow
// (low entropy) while the picture is full of small edges. BGR.
cv::Mat hazy_foliage(uint64_t seed);

enum class FloorStyle {
  kPlain,   // uniform floor paint with sensor noise and lighting falloff
  kCarpet,  // fine random texture
  kTiles,   // square tiles with grout lines
};

struct FloorScene {
  cv::Mat image;                   // BGR, kSceneWidth x kSceneHeight
  std::optional<cv::Rect> object;  // true image box of the object, if any
};

// A floor seen from above with the camera pitched `pitch_deg` (-90 = straight
// down; perspective narrows the far part for shallower pitches). With
// `with_object`, a box lies on the floor ahead of the robot (above the image
// centre, off the bottom reference strip).
FloorScene floor_from_above(double pitch_deg, FloorStyle style, bool with_object, uint64_t seed);

}  // namespace monocle::test

#endif
