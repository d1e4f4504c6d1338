// Typed settings of the optical_flow agent, read once from the validated
// parameters at create().
#ifndef MONOCLE_PLUGINS_OPTICAL_FLOW_FLOW_CONFIG_HPP
#define MONOCLE_PLUGINS_OPTICAL_FLOW_FLOW_CONFIG_HPP

#include <monocle/sdk/agent_plugin.hpp>

namespace monocle::agents::optical_flow {

enum class TtcMethod { kRobustFit, kPerVectorCentre };

struct TrackerSettings {
  int max_corners = 150;
  double redetect_below = 0.6;
  int fast_threshold = 20;
  int lk_window_px = 21;
  int lk_levels = 3;
  double fb_max_error_px = 1.0;
};

struct TextureSettings {
  int analysis_width_px = 160;
  double gradient_threshold = 4.0;
};

struct ConfidenceSettings {
  double texture_share_full = 0.15;
  int full_support_points = 60;
  double floor = 0.1;
  double ceiling = 0.95;
  // A camera known to look down at the floor sees the floor sliding past, not
  // something ahead: flow's answer is moot there and confidence falls to the
  // floor value between these downward pitches (the floor agent's scene).
  double floor_pitch_start_deg = 20.0;
  double floor_pitch_full_deg = 45.0;
};

struct FlowConfig {
  TtcMethod method = TtcMethod::kRobustFit;
  double ttc_threshold_s = 2.0;
  double obstacle_vector_share = 0.3;
  double min_centre_radius_px = 10.0;
  double ransac_threshold_px = 2.0;
  int min_inliers = 12;
  double max_ttc_s = 100.0;
  double max_gap_s = 1.0;
  TrackerSettings tracker;
  TextureSettings texture;
  ConfidenceSettings confidence;
};

// Throws std::invalid_argument for combinations the per-value ranges cannot
// express (e.g. a floor above the ceiling).
FlowConfig read_flow_config(const sdk::Params& params);

}  // namespace monocle::agents::optical_flow

#endif
