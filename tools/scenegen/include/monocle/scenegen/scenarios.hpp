// The synthetic suite: scenes, camera paths, nuisances and the definition of
// "obstacle" each clip's labels use (docs/evaluation.md).
#ifndef MONOCLE_SCENEGEN_SCENARIOS_HPP
#define MONOCLE_SCENEGEN_SCENARIOS_HPP

#include "monocle/scenegen/render.hpp"

#include <string>
#include <vector>

namespace monocle::scene {

// A camera pose at a time; the path is linear between keyframes.
struct Keyframe {
  double t = 0.0;
  Pose pose;
};

Pose pose_at(const std::vector<Keyframe>& path, double t);

struct Nuisances {
  double noise_sigma = 3.0;          // gray levels, per channel, per frame
  double exposure_amplitude = 0.08;  // gain swings by this share
  double exposure_period_s = 3.7;
  double blur_sigma = 0.6;  // optics, pixels
};

// What makes a frame an obstacle frame: something that is not floor, nearer
// than danger_distance_m, covering at least min_central_share of the central
// region (the central `central_fraction` of the width and of the height).
struct ObstacleRule {
  double danger_distance_m = 1.5;
  double min_central_share = 0.2;
  double central_fraction = 0.5;
};

struct Scenario {
  std::string name;
  std::string description;
  Scene scene;
  std::vector<Keyframe> path;
  Camera camera;
  double fps = 15.0;
  int frames = 90;
  Nuisances nuisances;
  ObstacleRule rule;
};

// The whole suite; textures vary with `seed`, geometry and paths do not.
std::vector<Scenario> standard_scenarios(uint32_t seed);

}  // namespace monocle::scene

#endif
