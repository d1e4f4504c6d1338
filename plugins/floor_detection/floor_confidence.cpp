#include "floor_confidence.hpp"

#include <monocle/plugins/common/orientation.hpp>

#include <algorithm>

namespace monocle::agents::floor_detection {

using plugins::common::linear_ramp;

double floor_view_confidence(double active_pitch_deg, std::optional<double> downward_pitch_deg) {
  if (!downward_pitch_deg.has_value()) return 0.0;
  // Ease-out ramp from the activation pitch to straight down: rises fast
  // once the floor fills the view, saturates towards -90.
  const double ramp = linear_ramp(*downward_pitch_deg, active_pitch_deg, 90.0);
  return kMostSure * (1.0 - (1.0 - ramp) * (1.0 - ramp));
}

double below_horizon_share(const plugins::common::FloorCamera& camera, cv::Size frame) {
  if (frame.height <= 0) return 0.0;
  const double horizon = plugins::common::horizon_row(camera, camera.cx);
  return std::clamp((frame.height - horizon) / frame.height, 0.0, 1.0);
}

double geometric_view(double below_share) {
  return linear_ramp(below_share, 0.1, 0.4);
}

double floor_grounds(const FloorEvidence& evidence) {
  // Hand-shaped: each weak ground roughly halves the odds the answer rests on.
  const double memory = evidence.memory_checked ? 1.0 : 0.5;
  const double strip = 1.0 - 0.5 * std::clamp(evidence.strip_unlike_share, 0.0, 1.0);
  const double bound = evidence.contact_below_image ? 0.6 : 1.0;
  return memory * strip * bound;
}

double floor_quality(const FloorEvidence& evidence) {
  const double seen = linear_ramp(evidence.floor_seen_share, 0.05, 0.25);
  return (0.3 + 0.7 * seen) * (0.5 + 0.5 * std::clamp(evidence.consistency, 0.0, 1.0)) *
         (0.15 + 0.85 * std::clamp(evidence.distinctness, 0.0, 1.0)) * floor_grounds(evidence);
}

}  // namespace monocle::agents::floor_detection
