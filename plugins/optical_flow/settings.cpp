#include "settings.hpp"

#include "descriptor.hpp"

#include <stdexcept>
#include <string>

namespace monocle::agents::optical_flow {
namespace {

TtcMethod ttc_method_of(const std::string& method) {
  if (method == ttc_methods::kPerObject) return TtcMethod::kPerObject;
  if (method == ttc_methods::kRobustFit) return TtcMethod::kRobustFit;
  if (method == ttc_methods::kPerVectorCentre) return TtcMethod::kPerVectorCentre;
  throw std::invalid_argument(std::string(keys::kTtcMethod) + ": unknown choice '" + method + "'");
}

}  // namespace

Settings read_settings(const sdk::Params& params) {
  Settings settings{
      .method = ttc_method_of(params.text(keys::kTtcMethod)),
      .max_regions = params.integer(keys::kMaxRegions),
      .min_region_points = params.integer(keys::kMinRegionPoints),
      .obstacle_vector_share = params.number(keys::kObstacleVectorShare),
      .min_centre_radius_px = params.number(keys::kMinCentreRadius),
      .ransac_threshold_px = params.number(keys::kRansacThreshold),
      .min_inliers = params.integer(keys::kMinInliers),
      .max_ttc_s = params.number(keys::kMaxTtc),
      .max_gap_s = params.number(keys::kMaxGap),
      .baseline_s = params.number(keys::kBaseline),
      .track_width_px = params.integer(keys::kTrackWidth),
      .tracker =
          {
              .max_corners = params.integer(keys::kMaxCorners),
              .redetect_below = params.number(keys::kRedetectBelow),
              .fast_threshold = params.integer(keys::kFastThreshold),
              .lk_window_px = params.integer(keys::kLkWindow),
              .lk_levels = params.integer(keys::kLkLevels),
              .fb_max_error_px = params.number(keys::kFbMaxError),
          },
      .texture =
          {
              .analysis_width_px = params.integer(keys::kAnalysisWidth),
              .gradient_threshold = params.number(keys::kGradientThreshold),
          },
      .confidence =
          {
              .texture_share_full = params.number(keys::kTextureShareFull),
              .full_support_points = params.integer(keys::kFullSupportPoints),
              .floor = params.number(keys::kConfidenceFloor),
              .ceiling = params.number(keys::kConfidenceCeiling),
              .floor_pitch_start_deg = params.number(keys::kFloorPitchStart),
              .floor_pitch_full_deg = params.number(keys::kFloorPitchFull),
              .floor_full_support_points = params.integer(keys::kFloorFullSupport),
              .distance_confidence_gain = params.number(keys::kDistanceConfidenceGain),
          },
      .floor =
          {
              .speed =
                  {
                      .max_distance_m = params.number(keys::kFloorMaxDistance),
                      .min_points = params.integer(keys::kFloorMinPoints),
                      .tolerance = params.number(keys::kFloorTolerance),
                      .noise_px = params.number(keys::kFloorNoise),
                      .window_s = params.number(keys::kFloorSpeedWindow),
                  },
              .min_moving_speed_mps = params.number(keys::kMinMovingSpeed),
          },
  };
  if (settings.confidence.floor_pitch_full_deg < settings.confidence.floor_pitch_start_deg) {
    throw std::invalid_argument("floor_pitch_full_deg must not be below floor_pitch_start_deg");
  }
  if (settings.confidence.floor > settings.confidence.ceiling) {
    throw std::invalid_argument("confidence_floor must not exceed confidence_ceiling");
  }
  if (settings.min_region_points > settings.tracker.max_corners) {
    throw std::invalid_argument("min_region_points must not exceed max_corners");
  }
  if (settings.min_inliers > settings.tracker.max_corners) {
    throw std::invalid_argument("min_inliers must not exceed max_corners");
  }
  return settings;
}

}  // namespace monocle::agents::optical_flow
