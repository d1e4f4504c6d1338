// Where each tracked point was a while ago, so that expansion is measured
// over a baseline of a few tenths of a second rather than one frame interval.
//
// At 30 fps an object 2 s away grows by under 2 % between frames: a point
// 50 px from its focus of expansion moves under 1 px, which is within the
// fit's inlier tolerance of a static background, so one frame pair cannot
// tell the object from what is behind it, and tracking noise is a large part
// of the expansion. Over 0.2-0.4 s the same growth is 10-20 %. Two anchors
// (every point's position at an anchor time) are renewed in turn, each after
// 2 x baseline_s, half a period apart; the older one gives the pairs, so the
// baseline stays between baseline_s and 2 x baseline_s once running. For a
// constant closing speed TTC = dt / (s - 1) is exact over any baseline.
#ifndef MONOCLE_PLUGINS_OPTICAL_FLOW_TRACK_ANCHORS_HPP
#define MONOCLE_PLUGINS_OPTICAL_FLOW_TRACK_ANCHORS_HPP

#include "feature_tracker.hpp"

#include <opencv2/core.hpp>

#include <array>
#include <vector>

namespace monocle::agents::optical_flow {

class TrackAnchors {
 public:
  TrackAnchors(double baseline_s, int min_points) noexcept
      : period_s_(2.0 * baseline_s), min_points_(min_points) {}

  // Tracking (re)started at `time_s`: every reference point is anchored there.
  void restart(const FeatureTracker& tracker, double time_s);

  // After tracker.advance() at `time_s`: survivors keep their anchors, new
  // corners have none. Fills `from` (anchored positions) and `to` (positions
  // now) from the oldest anchor with at least min_points survivors (the last
  // frame pair when none has) and returns its baseline in seconds; then
  // renews the anchors that are due.
  double pairs(const FeatureTracker& tracker, double time_s, double frame_dt_s,
               std::vector<cv::Point2f>& from, std::vector<cv::Point2f>& to);

 private:
  struct Anchor {
    double time_s = 0.0;
    double renew_at_s = 0.0;
    std::vector<cv::Point2f> positions;  // per reference point; NaN: not anchored
    std::vector<cv::Point2f> carried;    // scratch for the survivors' anchors
    int anchored = 0;
  };

  double period_s_;
  int min_points_;
  std::array<Anchor, 2> anchors_;
};

}  // namespace monocle::agents::optical_flow

#endif
