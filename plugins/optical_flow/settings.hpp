// Typed settings of the optical_flow agent, read once from the validated
// parameters at create(). No defaults here: the descriptor declares them.
#ifndef MONOCLE_PLUGINS_OPTICAL_FLOW_SETTINGS_HPP
#define MONOCLE_PLUGINS_OPTICAL_FLOW_SETTINGS_HPP

#include "floor_speed.hpp"

#include <monocle/sdk/agent_plugin.hpp>

namespace monocle::agents::optical_flow {

enum class TtcMethod { kPerObject, kRobustFit, kPerVectorCentre };

struct TrackerSettings {
  int max_corners;
  double redetect_below;
  int fast_threshold;
  int lk_window_px;
  int lk_levels;
  double fb_max_error_px;
};

struct TextureSettings {
  int analysis_width_px;
  double gradient_threshold;
};

struct ConfidenceSettings {
  double texture_share_full;
  int full_support_points;
  double floor;
  double ceiling;
  // A camera known to look down at the floor sees the floor sliding past, not
  // something ahead: flow's answer is moot there and confidence falls to the
  // floor value between these downward pitches (the floor agent's scene).
  double floor_pitch_start_deg;
  double floor_pitch_full_deg;
  // An answer founded on a distance (a measured speed, or a floor speed with
  // floor_full_support_points agreeing floor points) is better founded than
  // a TTC alone, which says when but not how near: its confidence closes
  // distance_confidence_gain of the gap to the ceiling.
  int floor_full_support_points;
  double distance_confidence_gain;
};

// Distance without a speed sensor: the forward speed from the floor's flow.
struct FloorDistanceSettings {
  FloorSpeedSettings speed;
  double min_moving_speed_mps;  // slower: stopped, no distance from TTC
};

struct Settings {
  TtcMethod method;
  int max_regions;
  int min_region_points;
  double obstacle_vector_share;
  double min_centre_radius_px;
  double ransac_threshold_px;
  int min_inliers;
  double max_ttc_s;
  double max_gap_s;
  double baseline_s;
  int track_width_px;
  TrackerSettings tracker;
  TextureSettings texture;
  ConfidenceSettings confidence;
  FloorDistanceSettings floor;
};

// Throws std::invalid_argument for combinations the per-value ranges cannot
// express (e.g. a floor above the ceiling).
[[nodiscard]] Settings read_settings(const sdk::Params& params);

}  // namespace monocle::agents::optical_flow

#endif
