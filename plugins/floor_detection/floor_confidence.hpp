// The floor agent's confidence curves: the probability that its obstacle
// answer is right, from how much floor the camera can see and how well the
// floor model tells floor from the rest. Hand-shaped, not calibrated
// (docs/agents-floor-detection.md gives the formulas).
#ifndef MONOCLE_FLOOR_DETECTION_FLOOR_CONFIDENCE_HPP
#define MONOCLE_FLOOR_DETECTION_FLOOR_CONFIDENCE_HPP

#include <monocle/plugins/common/floor_geometry.hpp>

#include <opencv2/core.hpp>

#include <optional>

namespace monocle::agents::floor_detection {

// Even with the floor in full view the model can be wrong (an obstacle
// that looks like the floor), so the agent never promises more.
inline constexpr double kMostSure = 0.95;

// Without a camera: from the downward pitch alone (the paper's floor agent),
// 0 below `active_pitch_deg` or when the orientation is unknown.
[[nodiscard]] double floor_view_confidence(double active_pitch_deg,
                                           std::optional<double> downward_pitch_deg);

// With a camera: the share of the frame's rows below the horizon at the
// image centre column (0 looking up, 1/2 level, 1 looking down).
[[nodiscard]] double below_horizon_share(const plugins::common::FloorCamera& camera,
                                         cv::Size frame);

// How much floor the view offers at all: 0 below 10 % of the rows under the
// horizon, 1 from 40 % (a level camera has 50 %).
[[nodiscard]] double geometric_view(double below_share);

// What one processed frame showed of the floor model's reliability.
struct FloorEvidence {
  double floor_seen_share = 0.0;  // cells seen as free floor, share of all cells
  double consistency = 1.0;       // share of the free floor without stray mismatches
  double distinctness = 1.0;      // share of the cells above the horizon unlike the floor
  // How much the answer can rest on the floor model this frame:
  bool memory_checked = true;        // the strip was checked against remembered floor
  double strip_unlike_share = 0.0;   // share of the strip unlike the remembered floor
  bool contact_below_image = false;  // the distance is only the image bottom's bound
};

// 0..1: little free floor in view, stray mismatches, or the floor model
// also "explaining" what is above the horizon (walls as plain as the floor)
// each lower it; so do weak grounds for the answer: a strip no memory
// vouches for (the first frame, or just after the light or the floor
// changed: an obstacle in the strip would be learnt as floor), a strip
// partly unlike the remembered floor (an obstacle may stand in it), and a
// distance that is only the bound of the image's bottom edge.
[[nodiscard]] double floor_quality(const FloorEvidence& evidence);
// The part of floor_quality from the grounds of the answer alone (memory,
// strip, bound), 0.15..1.
[[nodiscard]] double floor_grounds(const FloorEvidence& evidence);

}  // namespace monocle::agents::floor_detection

#endif
