#include "centre_votes.hpp"

#include <monocle/plugins/common/median.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace monocle::agents::optical_flow {

CentreVotes CentreVoter::vote(const std::vector<cv::Point2f>& from,
                              const std::vector<cv::Point2f>& to, const cv::Point2f& centre,
                              double dt_s, double ttc_threshold_s) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  CentreVotes votes;
  votes.median_ttc_s = kInfinity;
  ttcs_.clear();
  if (!(dt_s > 0.0)) return votes;
  int below = 0;
  for (std::size_t i = 0; i < from.size() && i < to.size(); ++i) {
    const double r_before = cv::norm(from[i] - centre);
    const double r_now = cv::norm(to[i] - centre);
    if (r_now < min_radius_px_) continue;
    const double growth = r_now - r_before;
    double ttc = growth > 0.0 ? dt_s * r_before / growth : kInfinity;
    if (ttc > max_ttc_s_) ttc = kInfinity;
    ttcs_.push_back(ttc);
    if (ttc < ttc_threshold_s) ++below;
  }
  votes.counted = static_cast<int>(ttcs_.size());
  if (ttcs_.empty()) return votes;
  votes.share_below = static_cast<double>(below) / static_cast<double>(ttcs_.size());
  votes.median_ttc_s = plugins::common::median_of(ttcs_);
  return votes;
}

}  // namespace monocle::agents::optical_flow
