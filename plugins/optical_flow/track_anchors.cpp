#include "track_anchors.hpp"

#include <cmath>
#include <limits>
#include <utility>

namespace monocle::agents::optical_flow {
namespace {

const cv::Point2f kNotAnchored(std::numeric_limits<float>::quiet_NaN(),
                               std::numeric_limits<float>::quiet_NaN());

}  // namespace

void TrackAnchors::restart(const FeatureTracker& tracker, double time_s) {
  for (std::size_t k = 0; k < anchors_.size(); ++k) {
    Anchor& anchor = anchors_[k];
    anchor.time_s = time_s;
    // Staggered: the second anchor is first renewed after half a period.
    anchor.renew_at_s = time_s + period_s_ * (k == 0 ? 1.0 : 0.5);
    anchor.positions = tracker.reference_points();
    anchor.anchored = static_cast<int>(anchor.positions.size());
  }
}

double TrackAnchors::pairs(const FeatureTracker& tracker, double time_s, double frame_dt_s,
                           std::vector<cv::Point2f>& from, std::vector<cv::Point2f>& to) {
  const std::vector<int>& sources = tracker.matched_sources();
  const std::vector<cv::Point2f>& now = tracker.matched_to();
  const std::size_t reference_count = tracker.reference_points().size();
  // Survivor j of the last advance() is reference point j now.
  for (Anchor& anchor : anchors_) {
    anchor.carried.assign(reference_count, kNotAnchored);
    anchor.anchored = 0;
    for (std::size_t j = 0; j < sources.size() && j < reference_count; ++j) {
      const auto source = static_cast<std::size_t>(sources[j]);
      if (source >= anchor.positions.size() || std::isnan(anchor.positions[source].x)) continue;
      anchor.carried[j] = anchor.positions[source];
      ++anchor.anchored;
    }
    std::swap(anchor.positions, anchor.carried);
  }

  const Anchor* oldest = nullptr;
  for (const Anchor& anchor : anchors_) {
    if (anchor.anchored < min_points_ || !(time_s > anchor.time_s)) continue;
    if (oldest == nullptr || anchor.time_s < oldest->time_s) oldest = &anchor;
  }
  double baseline_s = frame_dt_s;
  if (oldest == nullptr) {
    from = tracker.matched_from();
    to = now;
  } else {
    from.clear();
    to.clear();
    for (std::size_t j = 0; j < now.size(); ++j) {
      if (std::isnan(oldest->positions[j].x)) continue;
      from.push_back(oldest->positions[j]);
      to.push_back(now[j]);
    }
    baseline_s = time_s - oldest->time_s;
  }

  for (Anchor& anchor : anchors_) {
    if (time_s < anchor.renew_at_s) continue;
    anchor.time_s = time_s;
    anchor.renew_at_s = time_s + period_s_;
    anchor.positions = tracker.reference_points();
    anchor.anchored = static_cast<int>(anchor.positions.size());
  }
  return baseline_s;
}

}  // namespace monocle::agents::optical_flow
