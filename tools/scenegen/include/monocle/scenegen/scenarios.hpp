// The synthetic suite: scenes, camera paths, nuisances and the definition of
// "obstacle" each clip's labels use (docs/evaluation.md). Every scenario is
// drawn once per seed: the seed sets its geometry (camera height, speed,
// distances, sizes), its lighting and blur, and its textures.
#ifndef MONOCLE_SCENEGEN_SCENARIOS_HPP
#define MONOCLE_SCENEGEN_SCENARIOS_HPP

#include "monocle/scenegen/render.hpp"

#include <optional>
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
  double drift_per_s = 0.0;            // slow gain drift: the gain is scaled by 1 + drift t
  std::optional<double> light_step_s;  // a sudden change of light (switched on or off) then
  double light_step_gain = 1.0;        // the gain from then on is scaled by this
  double blur_sigma = 0.6;             // optics, pixels
  double shutter_s = 0.0;              // motion blur: exposure time (0: none)
  int shutter_samples = 5;             // instants of the exposure the blur follows
};

// What makes a frame an obstacle frame. The *surface distance* is the
// smallest depth d such that non-floor surfaces nearer than or at d cover at
// least min_central_share of the central region (the central
// `central_fraction` of the width and of the height); its time to contact is
// d over the camera's speed along its optical axis. A frame is an obstacle
// frame when the distance is below danger_distance_m or, when the rule has
// one, the time to contact is below danger_ttc_s.
struct ObstacleRule {
  double danger_distance_m = 1.0;
  std::optional<double> danger_ttc_s = 2.0;
  double min_central_share = 0.2;
  double central_fraction = 0.5;
};

// What a scenario is made to show (its labels are computed, not set).
enum class Intent {
  clear,            // no obstacle frame
  obstacle_at_end,  // clear at the start, an obstacle at the end
  mixed,            // obstacle frames somewhere
};

struct Scenario {
  std::string name;  // the scenario, the same for every seed
  std::string description;
  uint32_t seed = 1;
  Intent intent = Intent::mixed;
  Scene scene;
  std::vector<Keyframe> path;
  Camera camera;
  double fps = 15.0;
  int frames = 90;
  Nuisances nuisances;
  ObstacleRule rule;
  // Drawn from the seed (within the scenario's range), as rendered.
  double camera_height_m = 1.0;  // optical centre above the floor, constant over the clip
  double speed_mps = 0.5;        // the camera's cruising speed (forward, or sideways for a pan)
  double pitch_deg = 0.0;        // mounting pitch at rest (the path's first pose)
};

// The clip of a scenario and seed: "<name>-s<seed>" (names its folder).
std::string clip_name(const Scenario& scenario);

// Every scenario drawn for one seed.
std::vector<Scenario> standard_scenarios(uint32_t seed);

// Every scenario for each seed, seed by seed.
std::vector<Scenario> standard_suite(const std::vector<uint32_t>& seeds);

// The seeds the suite is rendered with by default.
std::vector<uint32_t> default_seeds();

// Whole seeds to one side: the first half of `seeds` (rounded up) to tune on,
// the rest to report on, so no clip of a seed tuned on is reported.
struct SeedSplit {
  std::vector<uint32_t> tune;
  std::vector<uint32_t> report;
};
SeedSplit split_seeds(const std::vector<uint32_t>& seeds);

// The ranges every seed's draw stays within (camera height, speed).
inline constexpr double kMinCameraHeightM = 0.3;
inline constexpr double kMaxCameraHeightM = 1.5;
inline constexpr double kMinSpeedMps = 0.2;
inline constexpr double kMaxSpeedMps = 2.0;

}  // namespace monocle::scene

#endif
