// How near the plain surface is over time: distance and time to contact
// from the frames so far.
//
// - While the floor contact is seen, its distance is the answer and the
//   closing speed is the robust (Theil-Sen) slope of the recent distances
//   of the feet in view (or the host's speed, when it knows it): TTC = d / v.
//   Feet below the view count in the distance as the bottom row's floor
//   distance, which does not move, so they are kept out of the slope.
// - When the contact leaves the view (the camera is close to the wall) the
//   last distance is carried forward at the last closing speed, for at most
//   carry_forward_s: dead reckoning. Not clamped to the floor seen at the
//   bottom row: a contact that vanishes far above it was not passed but
//   lost (the floor merged into the surface), and the track knows better.
// - An established track gates the feet it is given: one far from its line
//   is replaced by the line's value until three in a row say the scene
//   changed (a patch of floor merged into the surface for a frame flips the
//   distance to the bottom row's bound and back).
// - With no contact ever seen, a surface seen whole (not cut by the image
//   border) still has an apparent size s: TTC = s / (ds/dt), the slope of
//   log s over the recent frames (Paparazzi's size divergence).
#ifndef MONOCLE_APPEARANCE_VARIATION_SURFACE_TRACK_HPP
#define MONOCLE_APPEARANCE_VARIATION_SURFACE_TRACK_HPP

#include <monocle/plugins/common/sliding_window.hpp>

#include <optional>
#include <utility>
#include <vector>

namespace monocle::agents::appearance_variation {

enum class EstimateSource {
  kNone,          // nothing known about the distance
  kContact,       // the floor contact is in view
  kExtrapolated,  // carried forward from a contact seen shortly before
  kGrowth,        // TTC from the apparent growth of the surface only
};

struct SurfaceEstimate {
  std::optional<double> distance_m;
  std::optional<double> ttc_s;
  EstimateSource source = EstimateSource::kNone;
  double closing_speed_mps = 0.0;  // diagnostic; 0 when unknown
};

struct SurfaceObservation {
  std::optional<double> contact_distance_m;  // contact in view (may be +inf)
  // The part of it that moves with the approach (feet in view only), for
  // the closing speed; the contact distance when absent.
  std::optional<double> moving_distance_m;
  std::optional<double> bound_m;  // contact out of view: nearer than this
  std::optional<double> size_px;  // apparent size of a surface seen whole
  double speed_mps = -1.0;        // the host's forward speed, < 0 unknown
};

class SurfaceTrack {
 public:
  // `window_s`: the history the slopes are fitted over; `carry_s`: how long
  // a contact out of view is carried forward.
  SurfaceTrack(double window_s, double carry_s);

  // One frame at time `t_s`; frames come in time order.
  [[nodiscard]] SurfaceEstimate observe(double t_s, const SurfaceObservation& observation);
  // No plain surface ahead: forget it.
  void reset();

 private:
  void prune(double t_s);

  double window_s_;
  double carry_s_;
  using Samples = plugins::common::SlidingWindow<std::pair<double, double>>;
  Samples distances_;         // (t, metres)
  Samples moving_;            // (t, metres), for the speed
  Samples log_sizes_;         // (t, ln px)
  std::vector<double> work_;  // the median's scratch, kept from frame to frame
  std::optional<std::pair<double, double>> last_contact_;
  double last_speed_mps_ = 0.0;
  bool carrying_ = false;  // the last estimate was carried forward
  int outliers_ = 0;       // measured feet in a row off the track's line
};

}  // namespace monocle::agents::appearance_variation

#endif
