#include "flow_confidence.hpp"

#include <algorithm>

namespace monocle::optical_flow {
namespace {

double unit_clamp(double value) { return std::clamp(value, 0.0, 1.0); }

}  // namespace

double texture_quality(double textured_share, const ConfidenceSettings& settings) {
  return unit_clamp(textured_share / settings.texture_share_full);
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

}  // namespace monocle::optical_flow
