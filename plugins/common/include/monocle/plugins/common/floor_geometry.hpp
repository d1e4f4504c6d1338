// Where a pixel meets a flat floor: the geometry every shipped agent uses to
// turn an image position into metres (Ulrich and Nourbakhsh 2000; the
// "horizon" approach). The camera comes from the frame (ABI revision 2: the
// ontology's `camera` section, intrinsics for this frame's size) and its
// orientation from the frame's pitch and roll.
//
// Frames, right-handed: camera x right, y down, z along the optical axis;
// world X right, Y down (towards the floor), Z forward and level. The camera
// is pitched about its x axis (pitch_deg < 0 looks down) and rolled about its
// optical axis (positive = clockwise as seen from behind the camera).
#ifndef MONOCLE_PLUGINS_COMMON_FLOOR_GEOMETRY_HPP
#define MONOCLE_PLUGINS_COMMON_FLOOR_GEOMETRY_HPP

#include <monocle/agent_abi.h>

#include <opencv2/core.hpp>

#include <optional>

namespace monocle::plugins::common {

struct FloorCamera {
  double height_m = 0.0;
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
  double k1 = 0.0;
  double k2 = 0.0;
  double pitch_rad = 0.0;  // negative = looking down
  double roll_rad = 0.0;
  bool orientation_known = false;  // false: assumed level
};

// The camera of `frame` for floor geometry, or nullopt when the host states
// no camera (no `camera` section, or a revision-1 host). An unknown
// orientation is taken as level and said so in orientation_known.
[[nodiscard]] std::optional<FloorCamera> floor_camera_of(const monocle_frame& frame);

// Forward distance (along the level heading, metres) from the camera to the
// floor point seen at `pixel` (frame pixels, continuous coordinates), or
// +infinity when the ray does not go below the horizon.
[[nodiscard]] double floor_distance_m(const FloorCamera& camera, cv::Point2d pixel);

// The floor point seen at `pixel` as (lateral X, forward Z) metres, or
// nullopt at or above the horizon.
[[nodiscard]] std::optional<cv::Point2d> floor_point_m(const FloorCamera& camera,
                                                       cv::Point2d pixel);

// The pixel where the floor point (lateral X, forward Z) metres appears, or
// nullopt when it is behind the camera.
[[nodiscard]] std::optional<cv::Point2d> project_floor_point(const FloorCamera& camera,
                                                             cv::Point2d floor_xz);

// Depth of the floor point (lateral X, forward Z) metres along the camera's
// optical axis: how far it is in the camera's own view, the measure of a
// depth image and of a time to contact along the axis. Equal to the forward
// distance for a level camera; a camera looking down sees the floor at least
// its height times the sine of the pitch away.
[[nodiscard]] double floor_point_depth_m(const FloorCamera& camera, cv::Point2d floor_xz);

// The image row of the horizon at column `u` (the limit of the floor), which
// may lie outside the image.
[[nodiscard]] double horizon_row(const FloorCamera& camera, double u);

}  // namespace monocle::plugins::common

#endif
