#include "expansion_fit.hpp"

#include <opencv2/calib3d.hpp>

#include <cmath>
#include <limits>

namespace monocle::agents::optical_flow {
namespace {

constexpr int kRansacIterations = 2000;
constexpr double kRansacConfidence = 0.995;
constexpr int kRefineIterations = 10;
// Below this |I - sR| determinant the field is a translation: the fixed point
// lies (numerically) at infinity.
constexpr double kMinFixedPointDeterminant = 1e-8;

}  // namespace

ExpansionFit ExpansionFitter::fit(const std::vector<cv::Point2f>& from,
                                  const std::vector<cv::Point2f>& to) {
  ExpansionFit result;
  if (from.size() < 2 || from.size() != to.size() || static_cast<int>(from.size()) < min_inliers_) {
    return result;
  }
  const cv::Mat model =
      cv::estimateAffinePartial2D(from, to, inlier_mask_, cv::RANSAC, ransac_threshold_px_,
                                  kRansacIterations, kRansacConfidence, kRefineIterations);
  if (model.empty()) return result;

  // model = [a -b tx; b a ty] = [sR | t]
  const double a = model.at<double>(0, 0);
  const double b = model.at<double>(1, 0);
  const double tx = model.at<double>(0, 2);
  const double ty = model.at<double>(1, 2);
  result.scale = std::hypot(a, b);
  result.rotation_rad = std::atan2(b, a);
  result.translation = {tx, ty};
  result.inliers = cv::countNonZero(inlier_mask_);
  result.inlier_ratio = static_cast<double>(result.inliers) / static_cast<double>(from.size());
  result.valid = result.inliers >= min_inliers_;

  // Fixed point: (I - A) p = t with I - A = [1-a b; -b 1-a].
  const double determinant = (1.0 - a) * (1.0 - a) + b * b;
  if (determinant > kMinFixedPointDeterminant) {
    result.focus_of_expansion = cv::Point2d(((1.0 - a) * tx - b * ty) / determinant,
                                            (b * tx + (1.0 - a) * ty) / determinant);
  }
  return result;
}

double ttc_from_scale(double scale, double dt_s, double max_ttc_s) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  if (!(dt_s > 0.0) || !(scale > 1.0)) return kInfinity;
  const double ttc = dt_s / (scale - 1.0);
  if (ttc > max_ttc_s) return kInfinity;
  return ttc;
}

}  // namespace monocle::agents::optical_flow
