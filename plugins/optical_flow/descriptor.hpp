// The optical_flow agent's static description: id, version and every declared
// parameter. Lives in the implementation library so tests can build Params
// from the same declared defaults the host would apply.
#ifndef MONOCLE_PLUGINS_OPTICAL_FLOW_DESCRIPTOR_HPP
#define MONOCLE_PLUGINS_OPTICAL_FLOW_DESCRIPTOR_HPP

#include <monocle/agent_abi.h>

// Parameter keys, shared by the descriptor and the settings reader.
namespace monocle::agents::optical_flow::keys {
inline constexpr const char* kTtcMethod = "ttc_method";
inline constexpr const char* kMaxRegions = "max_regions";
inline constexpr const char* kMinRegionPoints = "min_region_points";
inline constexpr const char* kObstacleVectorShare = "obstacle_vector_share";
inline constexpr const char* kMinCentreRadius = "min_centre_radius_px";
inline constexpr const char* kTrackWidth = "track_width_px";
inline constexpr const char* kMaxCorners = "max_corners";
inline constexpr const char* kRedetectBelow = "redetect_below";
inline constexpr const char* kFastThreshold = "fast_threshold";
inline constexpr const char* kLkWindow = "lk_window_px";
inline constexpr const char* kLkLevels = "lk_levels";
inline constexpr const char* kFbMaxError = "fb_max_error_px";
inline constexpr const char* kRansacThreshold = "ransac_threshold_px";
inline constexpr const char* kMinInliers = "min_inliers";
inline constexpr const char* kFullSupportPoints = "full_support_points";
inline constexpr const char* kMaxTtc = "max_ttc_s";
inline constexpr const char* kMaxGap = "max_gap_s";
inline constexpr const char* kBaseline = "baseline_s";
inline constexpr const char* kAnalysisWidth = "analysis_width_px";
inline constexpr const char* kGradientThreshold = "gradient_threshold";
inline constexpr const char* kTextureShareFull = "texture_share_full";
inline constexpr const char* kConfidenceFloor = "confidence_floor";
inline constexpr const char* kConfidenceCeiling = "confidence_ceiling";
inline constexpr const char* kFloorPitchStart = "floor_pitch_start_deg";
inline constexpr const char* kFloorPitchFull = "floor_pitch_full_deg";
inline constexpr const char* kFloorMaxDistance = "floor_max_distance_m";
inline constexpr const char* kFloorMinPoints = "floor_min_points";
inline constexpr const char* kFloorTolerance = "floor_tolerance";
inline constexpr const char* kFloorNoise = "floor_noise_px";
inline constexpr const char* kFloorSpeedWindow = "floor_speed_window_s";
inline constexpr const char* kMinMovingSpeed = "min_moving_speed_mps";
inline constexpr const char* kFloorFullSupport = "floor_full_support_points";
inline constexpr const char* kDistanceConfidenceGain = "distance_confidence_gain";
}  // namespace monocle::agents::optical_flow::keys

// The choices of keys::kTtcMethod.
namespace monocle::agents::optical_flow::ttc_methods {
inline constexpr const char* kPerObject = "per_object";
inline constexpr const char* kRobustFit = "robust_fit";
inline constexpr const char* kPerVectorCentre = "per_vector_centre";
}  // namespace monocle::agents::optical_flow::ttc_methods

namespace monocle::agents::optical_flow {

const monocle_agent_descriptor& optical_flow_descriptor() noexcept;

}  // namespace monocle::agents::optical_flow

#endif
