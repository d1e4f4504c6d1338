#include "flow_confidence.hpp"

#include <algorithm>
#include <cmath>

namespace monocle::agents::optical_flow {
namespace {

double unit_clamp(double value) {
  return std::clamp(value, 0.0, 1.0);
}

}  // namespace

double texture_quality(double textured_share, const ConfidenceSettings& settings) {
  return unit_clamp(textured_share / settings.texture_share_full);
}

double forward_view_quality(const monocle_frame& frame, const ConfidenceSettings& settings) {
  if (frame.orientation_known == 0 || !std::isfinite(frame.pitch_deg)) return 1.0;
  const double down = -static_cast<double>(frame.pitch_deg);
  const double span = settings.floor_pitch_full_deg - settings.floor_pitch_start_deg;
  if (span <= 0.0) return down >= settings.floor_pitch_full_deg ? 0.0 : 1.0;
  return 1.0 - unit_clamp((down - settings.floor_pitch_start_deg) / span);
}

double tracking_quality(int attempted, int inliers, const ConfidenceSettings& settings) {
  if (attempted <= 0 || inliers <= 0) return 0.0;
  const double agreeing_share = static_cast<double>(inliers) / static_cast<double>(attempted);
  const double support =
      static_cast<double>(inliers) / static_cast<double>(settings.full_support_points);
  return unit_clamp(agreeing_share) * unit_clamp(support);
}

double scene_confidence(double texture_q, const ConfidenceSettings& settings) {
  return settings.floor + (settings.ceiling - settings.floor) * unit_clamp(texture_q);
}

double result_confidence(double texture_q, double tracking_q, const ConfidenceSettings& settings) {
  return settings.floor +
         (settings.ceiling - settings.floor) * unit_clamp(texture_q) * unit_clamp(tracking_q);
}

}  // namespace monocle::agents::optical_flow
