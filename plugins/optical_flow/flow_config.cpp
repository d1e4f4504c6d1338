#include "flow_config.hpp"

#include <stdexcept>
#include <string>

namespace monocle::agents::optical_flow {

FlowConfig read_flow_config(const sdk::Params& params) {
  FlowConfig config;
  const std::string method = params.text("ttc_method");
  if (method == "robust_fit") {
    config.method = TtcMethod::kRobustFit;
  } else if (method == "per_vector_centre") {
    config.method = TtcMethod::kPerVectorCentre;
  } else {
    throw std::invalid_argument("ttc_method: unknown choice '" + method + "'");
  }
  config.ttc_threshold_s = params.number("ttc_threshold_s");
  config.obstacle_vector_share = params.number("obstacle_vector_share");
  config.min_centre_radius_px = params.number("min_centre_radius_px");
  config.ransac_threshold_px = params.number("ransac_threshold_px");
  config.min_inliers = params.integer("min_inliers");
  config.max_ttc_s = params.number("max_ttc_s");
  config.max_gap_s = params.number("max_gap_s");

  config.tracker.max_corners = params.integer("max_corners");
  config.tracker.redetect_below = params.number("redetect_below");
  config.tracker.fast_threshold = params.integer("fast_threshold");
  config.tracker.lk_window_px = params.integer("lk_window_px");
  config.tracker.lk_levels = params.integer("lk_levels");
  config.tracker.fb_max_error_px = params.number("fb_max_error_px");

  config.texture.analysis_width_px = params.integer("analysis_width_px");
  config.texture.gradient_threshold = params.number("gradient_threshold");

  config.confidence.texture_share_full = params.number("texture_share_full");
  config.confidence.full_support_points = params.integer("full_support_points");
  config.confidence.floor = params.number("confidence_floor");
  config.confidence.ceiling = params.number("confidence_ceiling");
  config.confidence.floor_pitch_start_deg = params.number("floor_pitch_start_deg");
  config.confidence.floor_pitch_full_deg = params.number("floor_pitch_full_deg");
  if (config.confidence.floor_pitch_full_deg < config.confidence.floor_pitch_start_deg) {
    throw std::invalid_argument("floor_pitch_full_deg must not be below floor_pitch_start_deg");
  }

  if (config.confidence.floor > config.confidence.ceiling) {
    throw std::invalid_argument("confidence_floor must not exceed confidence_ceiling");
  }
  if (config.min_inliers > config.tracker.max_corners) {
    throw std::invalid_argument("min_inliers must not exceed max_corners");
  }
  return config;
}

}  // namespace monocle::agents::optical_flow
