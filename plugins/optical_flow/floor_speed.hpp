// The camera's forward speed from the floor's flow and the known camera
// height: ground-plane ego-motion, the scale a single camera lacks.
//
// A tracked point on a flat floor back-projects (floor_geometry.hpp) to a
// floor position (X lateral, Z forward) at the anchor time and now. For a
// camera that moves over the floor (forward, sideways) and turns about the
// vertical (yaw psi), every floor point obeys the same planar rigid motion
//   dX = X_now - X_then = psi * Z_then - Tx
//   dZ = Z_then - Z_now = psi * X_then + Tz
// (small psi over a baseline of a few tenths of a second), so the forward
// speed is Tz / baseline. The three unknowns are fitted by weighted least
// squares over the points that agree, found by trimming: a point on a wall
// or an object above the floor back-projects too far and seems to move
// faster, a reflection or a slipped track disagrees at random. Points near
// the horizon are left out: one pixel there is metres of floor.
//
// Each frame's measurement is smoothed by the median over a short window, so
// one bad frame pair does not jump the speed (and so the distance).
#ifndef MONOCLE_PLUGINS_OPTICAL_FLOW_FLOOR_SPEED_HPP
#define MONOCLE_PLUGINS_OPTICAL_FLOW_FLOOR_SPEED_HPP

#include <monocle/plugins/common/sliding_window.hpp>

#include <monocle/plugins/common/floor_geometry.hpp>

#include <opencv2/core.hpp>

#include <vector>

namespace monocle::agents::optical_flow {

struct FloorSpeedSettings {
  double max_distance_m;  // floor points farther than this are too coarse to use
  int min_points;         // fewer agreeing floor points: no speed
  double tolerance;       // agreement, share of the forward displacement
  double noise_px;        // tracking noise allowed on top, in pixels
  double window_s;        // smoothing window
};

struct FloorSpeed {
  bool known = false;
  double speed_mps = 0.0;  // forward, over the floor; negative: backing away
  int floor_points = 0;    // points that agreed in the latest measurement
  // Standard error of the latest measurement (the agreeing points' spread
  // over the root of their number): a speed within a few of these of zero is
  // not told from standing still.
  double standard_error_mps = 0.0;
};

class FloorSpeedEstimator {
 public:
  explicit FloorSpeedEstimator(const FloorSpeedSettings& settings) : settings_(settings) {}

  // Forgets the window (tracking restarted).
  void reset() noexcept { window_.clear(); }

  // Measures the speed from the pairs `from` (positions `baseline_s` ago) ->
  // `to` (positions at `time_s`) and returns the smoothed speed.
  FloorSpeed update(const plugins::common::FloorCamera& camera,
                    const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to,
                    double baseline_s, double time_s);

 private:
  struct FloorPair {
    cv::Point2d then_m;  // (X, Z) at the anchor time
    double dx_m;
    double dz_m;
    double noise_m;  // displacement one tracking error of noise_px makes here
  };
  struct Motion {
    double yaw_rad = 0.0;
    double tx_m = 0.0;
    double tz_m = 0.0;
  };
  struct Sample {
    double time_s;
    double speed_mps;
    int floor_points;
    double standard_error_mps;
  };

  [[nodiscard]] FloorSpeed measure(const plugins::common::FloorCamera& camera,
                                   const std::vector<cv::Point2f>& from,
                                   const std::vector<cv::Point2f>& to, double baseline_s);
  // Within the tolerance (times `widening`) of the motion, laterally and forward.
  [[nodiscard]] bool agrees(const FloorPair& pair, const Motion& motion, double widening) const;
  [[nodiscard]] bool fit(Motion& motion) const;
  // Forward residual spread of the agreeing points over sqrt(their number).
  [[nodiscard]] double forward_standard_error_m(const Motion& motion, int agreeing) const;

  FloorSpeedSettings settings_;
  plugins::common::SlidingWindow<Sample> window_;  // no allocation once warm
  // Scratch reused from frame to frame.
  std::vector<FloorPair> pairs_;
  std::vector<char> agreeing_;
  std::vector<double> sorted_;
};

}  // namespace monocle::agents::optical_flow

#endif
