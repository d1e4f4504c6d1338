// Robust time to contact from a whole flow field: a RANSAC similarity
// (scale, rotation, translation) fitted to the tracked pairs. Approaching a
// surface scales the image about the focus of expansion; a pan only
// translates and an in-plane rotation only rotates, so neither reads as an
// approach, wherever the focus of expansion lies.
#ifndef MONOCLE_PLUGINS_OPTICAL_FLOW_EXPANSION_FIT_HPP
#define MONOCLE_PLUGINS_OPTICAL_FLOW_EXPANSION_FIT_HPP

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace monocle::agents::optical_flow {

struct ExpansionFit {
  bool valid = false;  // enough inliers for a trustworthy fit
  double scale = 1.0;  // s: > 1 expanding (approaching), < 1 receding
  double rotation_rad = 0.0;
  cv::Point2d translation{0.0, 0.0};
  // The fit's fixed point (I - sR) p = t; absent when the field is (nearly)
  // a pure translation, which has no finite fixed point.
  std::optional<cv::Point2d> focus_of_expansion;
  int inliers = 0;
  double inlier_ratio = 0.0;  // inliers / pairs fitted
};

class ExpansionFitter {
 public:
  ExpansionFitter(double ransac_threshold_px, int min_inliers)
      : ransac_threshold_px_(ransac_threshold_px), min_inliers_(min_inliers) {}

  ExpansionFit fit(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to);

 private:
  double ransac_threshold_px_;
  int min_inliers_;
  std::vector<std::uint8_t> inlier_mask_;
};

// Time to contact (s) for an image scale change `scale` over `dt_s`:
// Z_now / v = dt / (s - 1). Infinite (not approaching) for s <= 1 and for
// times beyond `max_ttc_s`, which tracking noise cannot tell from no motion.
double ttc_from_scale(double scale, double dt_s, double max_ttc_s);

}  // namespace monocle::agents::optical_flow

#endif
