#include "flow_config.hpp"

#include "descriptor.hpp"

#include <stdexcept>
#include <string>

namespace monocle::agents::optical_flow {

FlowConfig read_flow_config(const sdk::Params& params) {
  FlowConfig config;
  const std::string method = params.text(keys::kTtcMethod);
  if (method == ttc_methods::kRobustFit) {
    config.method = TtcMethod::kRobustFit;
  } else if (method == ttc_methods::kPerVectorCentre) {
    config.method = TtcMethod::kPerVectorCentre;
  } else {
    throw std::invalid_argument(std::string(keys::kTtcMethod) + ": unknown choice '" + method +
                                "'");
  }
  config.ttc_threshold_s = params.number(keys::kTtcThreshold);
  config.obstacle_vector_share = params.number(keys::kObstacleVectorShare);
  config.min_centre_radius_px = params.number(keys::kMinCentreRadius);
  config.ransac_threshold_px = params.number(keys::kRansacThreshold);
  config.min_inliers = params.integer(keys::kMinInliers);
  config.max_ttc_s = params.number(keys::kMaxTtc);
  config.max_gap_s = params.number(keys::kMaxGap);

  config.tracker.max_corners = params.integer(keys::kMaxCorners);
  config.tracker.redetect_below = params.number(keys::kRedetectBelow);
  config.tracker.fast_threshold = params.integer(keys::kFastThreshold);
  config.tracker.lk_window_px = params.integer(keys::kLkWindow);
  config.tracker.lk_levels = params.integer(keys::kLkLevels);
  config.tracker.fb_max_error_px = params.number(keys::kFbMaxError);

  config.texture.analysis_width_px = params.integer(keys::kAnalysisWidth);
  config.texture.gradient_threshold = params.number(keys::kGradientThreshold);

  config.confidence.texture_share_full = params.number(keys::kTextureShareFull);
  config.confidence.full_support_points = params.integer(keys::kFullSupportPoints);
  config.confidence.floor = params.number(keys::kConfidenceFloor);
  config.confidence.ceiling = params.number(keys::kConfidenceCeiling);
  config.confidence.floor_pitch_start_deg = params.number(keys::kFloorPitchStart);
  config.confidence.floor_pitch_full_deg = params.number(keys::kFloorPitchFull);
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
