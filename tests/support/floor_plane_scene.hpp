// A textured floor plane seen by a given camera (level or pitched), with an
// optional box standing on it, rendered by projecting with the shipped floor
// geometry (plugins/common/floor_geometry.hpp), so a test knows exactly how
// far the box's front face stands. Deterministic for a seed.
#ifndef MONOCLE_TESTS_FLOOR_PLANE_SCENE_HPP
#define MONOCLE_TESTS_FLOOR_PLANE_SCENE_HPP

#include <monocle/agent_abi.h>

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>

namespace monocle::test {

struct BoxOnFloor {
  double distance_m;  // forward distance of its front face
  double lateral_m;   // centre, metres right of the camera
  double width_m;
  double height_m;
  double depth_m;
  // Its front face mottled (for tracking) instead of one flat colour.
  bool textured = false;
};

// The camera a host derives from `camera: {height_m, hfov_deg}` for a
// `size` image (square pixels, principal point at the centre).
monocle_camera camera_for(cv::Size size, double height_m, double hfov_deg);

// BGR image of a gray, mottled floor (with a far plain wall beyond the
// horizon) seen by `camera` pitched `pitch_deg`, with `box` (a saturated
// orange) on it. `travel_m`: how far the camera has moved forward over the
// floor (its texture slides past; the box's distance is from the camera).
cv::Mat floor_plane_scene(const monocle_camera& camera, cv::Size size, double pitch_deg,
                          const std::optional<BoxOnFloor>& box, uint64_t seed,
                          double travel_m = 0.0);

}  // namespace monocle::test

#endif
