// The paper's time to contact: one TTC per flow vector, taking the image
// centre as the focus of expansion, and an obstacle when enough vectors say
// contact is near. Kept for reproduction; it mistakes an off-centre approach
// or a pan for expansion about the centre (see docs/agents-optical-flow.md).
#ifndef MONOCLE_PLUGINS_OPTICAL_FLOW_CENTRE_VOTES_HPP
#define MONOCLE_PLUGINS_OPTICAL_FLOW_CENTRE_VOTES_HPP

#include <opencv2/core.hpp>

#include <vector>

namespace monocle::agents::optical_flow {

struct CentreVotes {
  int counted = 0;            // vectors far enough from the centre to vote
  double share_below = 0.0;   // share of counted vectors with TTC < threshold
  double median_ttc_s = 0.0;  // median over counted vectors (infinite if receding)
};

class CentreVoter {
 public:
  CentreVoter(double min_radius_px, double max_ttc_s)
      : min_radius_px_(min_radius_px), max_ttc_s_(max_ttc_s) {}

  // Per vector: TTC = dt * r_before / (r_now - r_before), with r the
  // distance from `centre`: dt / (s - 1) for the vector's own scale
  // s = r_now / r_before, the time left from now however long dt is (the
  // paper's r / (dr/dt) is the same for one frame interval); share_below counts those under
  // `ttc_threshold_s` (the frame's danger rule).
  CentreVotes vote(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to,
                   const cv::Point2f& centre, double dt_s, double ttc_threshold_s);

 private:
  double min_radius_px_;
  double max_ttc_s_;
  std::vector<double> ttcs_;
};

}  // namespace monocle::agents::optical_flow

#endif
