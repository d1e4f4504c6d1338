#include "floor_speed.hpp"

#include <monocle/plugins/common/median.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace monocle::agents::optical_flow {
namespace {

using plugins::common::FloorCamera;
using plugins::common::median_of;

// The first pass knows only the median motion (no yaw yet): it keeps what is
// roughly near it, and the fitted passes tighten to the set tolerance.
constexpr double kFirstPassWidening = 2.0;
constexpr int kFitPasses = 3;
// Keeps the weights finite for a point right under the camera.
constexpr double kNoiseFloorM = 0.005;

std::optional<cv::Point2d> usable_floor_point(const FloorCamera& camera, const cv::Point2f& pixel,
                                              double max_distance_m) {
  std::optional<cv::Point2d> point = plugins::common::floor_point_m(camera, cv::Point2d(pixel));
  if (!point.has_value() || !(point->y > 0.0) || point->y > max_distance_m) return std::nullopt;
  return point;
}

}  // namespace

FloorSpeed FloorSpeedEstimator::update(const FloorCamera& camera,
                                       const std::vector<cv::Point2f>& from,
                                       const std::vector<cv::Point2f>& to, double baseline_s,
                                       double time_s) {
  const FloorSpeed now = measure(camera, from, to, baseline_s);
  if (now.known) {
    window_.push_back({time_s, now.speed_mps, now.floor_points, now.standard_error_mps});
  }
  while (!window_.empty() && time_s - window_.front().time_s > settings_.window_s) {
    window_.pop_front();
  }
  FloorSpeed smoothed;
  smoothed.floor_points = now.floor_points;
  smoothed.standard_error_mps = now.standard_error_mps;
  if (window_.empty()) return smoothed;
  sorted_.clear();
  for (const Sample& sample : window_) sorted_.push_back(sample.speed_mps);
  smoothed.known = true;
  smoothed.speed_mps = median_of(sorted_);
  if (!now.known) {
    smoothed.floor_points = window_.back().floor_points;
    smoothed.standard_error_mps = window_.back().standard_error_mps;
  }
  return smoothed;
}

FloorSpeed FloorSpeedEstimator::measure(const FloorCamera& camera,
                                        const std::vector<cv::Point2f>& from,
                                        const std::vector<cv::Point2f>& to, double baseline_s) {
  FloorSpeed speed;
  if (!(baseline_s > 0.0)) return speed;
  pairs_.clear();
  for (std::size_t k = 0; k < from.size() && k < to.size(); ++k) {
    const auto then_m = usable_floor_point(camera, from[k], settings_.max_distance_m);
    const auto now_m = usable_floor_point(camera, to[k], settings_.max_distance_m);
    if (!then_m.has_value() || !now_m.has_value()) continue;
    // d(floor distance) / d(row) for a camera at this height: a level
    // camera's Z^2 / (f h), with h^2 added for the steep rays of a pitched one.
    const double per_px_m =
        (camera.height_m * camera.height_m + then_m->y * then_m->y) / (camera.height_m * camera.fy);
    pairs_.push_back({*then_m, now_m->x - then_m->x, then_m->y - now_m->y,
                      settings_.noise_px * per_px_m + kNoiseFloorM});
  }
  if (static_cast<int>(pairs_.size()) < settings_.min_points) return speed;

  Motion motion;
  sorted_.clear();
  for (const FloorPair& pair : pairs_) sorted_.push_back(pair.dz_m);
  motion.tz_m = median_of(sorted_);
  sorted_.clear();
  for (const FloorPair& pair : pairs_) sorted_.push_back(pair.dx_m);
  motion.tx_m = -median_of(sorted_);

  agreeing_.assign(pairs_.size(), 0);
  int agreeing = 0;
  for (int pass = 0; pass <= kFitPasses; ++pass) {
    const double widening = pass == 0 ? kFirstPassWidening : 1.0;
    agreeing = 0;
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
      agreeing_[k] = agrees(pairs_[k], motion, widening) ? 1 : 0;
      agreeing += agreeing_[k];
    }
    if (agreeing < settings_.min_points) return speed;
    if (pass == kFitPasses || !fit(motion)) break;
  }
  speed.known = true;
  speed.speed_mps = motion.tz_m / baseline_s;
  speed.floor_points = agreeing;
  speed.standard_error_mps = forward_standard_error_m(motion, agreeing) / baseline_s;
  return speed;
}

double FloorSpeedEstimator::forward_standard_error_m(const Motion& motion, int agreeing) const {
  constexpr int kUnknowns = 3;
  if (agreeing <= kUnknowns) return 0.0;
  double squares = 0.0;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (agreeing_[k] == 0) continue;
    const FloorPair& pair = pairs_[k];
    const double error = pair.dz_m - (motion.yaw_rad * pair.then_m.x + motion.tz_m);
    squares += error * error;
  }
  const double spread = std::sqrt(squares / static_cast<double>(agreeing - kUnknowns));
  return spread / std::sqrt(static_cast<double>(agreeing));
}

bool FloorSpeedEstimator::agrees(const FloorPair& pair, const Motion& motion,
                                 double widening) const {
  const double allowed = widening * (settings_.tolerance * std::abs(motion.tz_m) + pair.noise_m);
  const double dx_error = pair.dx_m - (motion.yaw_rad * pair.then_m.y - motion.tx_m);
  const double dz_error = pair.dz_m - (motion.yaw_rad * pair.then_m.x + motion.tz_m);
  return std::abs(dx_error) <= allowed && std::abs(dz_error) <= allowed;
}

bool FloorSpeedEstimator::fit(Motion& motion) const {
  // Weighted normal equations of (yaw, Tx, Tz): far points, whose floor
  // position one pixel moves by more, count for less.
  cv::Matx33d normal = cv::Matx33d::zeros();
  cv::Vec3d rhs(0.0, 0.0, 0.0);
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (agreeing_[k] == 0) continue;
    const FloorPair& pair = pairs_[k];
    const double weight = 1.0 / (pair.noise_m * pair.noise_m);
    const cv::Vec3d lateral(pair.then_m.y, -1.0, 0.0);
    const cv::Vec3d forward(pair.then_m.x, 0.0, 1.0);
    normal += weight * (lateral * lateral.t() + forward * forward.t());
    rhs += weight * (pair.dx_m * lateral + pair.dz_m * forward);
  }
  cv::Vec3d solution;
  if (!cv::solve(normal, rhs, solution, cv::DECOMP_CHOLESKY)) return false;
  motion = {solution[0], solution[1], solution[2]};
  return true;
}

}  // namespace monocle::agents::optical_flow
