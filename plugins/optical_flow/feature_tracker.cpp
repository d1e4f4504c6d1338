#include "feature_tracker.hpp"

#include <opencv2/features2d.hpp>
#include <opencv2/video/tracking.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace monocle::agents::optical_flow {
namespace {

constexpr int kFastThresholdMin = 5;
constexpr int kFastThresholdMax = 120;
// Spare cells so that the strongest corners can spread over the image even
// when part of it is plain.
constexpr double kCellsPerCorner = 1.5;

bool inside(const cv::Point2f& point, const cv::Size& size) {
  return point.x >= 0.0F && point.y >= 0.0F && point.x < static_cast<float>(size.width) &&
         point.y < static_cast<float>(size.height);
}

}  // namespace

FeatureTracker::FeatureTracker(const TrackerSettings& settings)
    : settings_(settings),
      window_(settings.lk_window_px, settings.lk_window_px),
      criteria_(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01),
      fast_threshold_(settings.fast_threshold) {
  const auto capacity = static_cast<std::size_t>(settings.max_corners);
  for (auto* points : {&reference_points_, &tracked_points_, &back_points_, &from_, &to_}) {
    points->reserve(capacity);
  }
  status_.reserve(capacity);
  back_status_.reserve(capacity);
}

void FeatureTracker::reset() noexcept {
  has_reference_ = false;
  reference_points_.clear();
  from_.clear();
  to_.clear();
  sources_.clear();
  attempted_ = 0;
}

void FeatureTracker::build_pyramid(const cv::Mat& gray, std::vector<cv::Mat>& pyramid) const {
  cv::buildOpticalFlowPyramid(gray, pyramid, window_, settings_.lk_levels, true);
}

void FeatureTracker::start(const cv::Mat& gray) {
  reset();
  build_pyramid(gray, reference_pyramid_);
  top_up(gray);
  has_reference_ = true;
}

void FeatureTracker::advance(const cv::Mat& gray) {
  if (!has_reference_) {
    start(gray);
    return;
  }
  build_pyramid(gray, current_pyramid_);
  track_pairs(gray.size());
  // The tracked positions become the next reference points.
  reference_points_.assign(to_.begin(), to_.end());
  std::swap(reference_pyramid_, current_pyramid_);
  if (static_cast<double>(reference_points_.size()) <
      settings_.redetect_below * settings_.max_corners) {
    top_up(gray);
  }
}

void FeatureTracker::track_pairs(const cv::Size& image_size) {
  from_.clear();
  to_.clear();
  sources_.clear();
  attempted_ = static_cast<int>(reference_points_.size());
  if (reference_points_.empty()) return;

  // LK's per-point residual is not used: cv::noArray() spares computing it.
  cv::calcOpticalFlowPyrLK(reference_pyramid_, current_pyramid_, reference_points_, tracked_points_,
                           status_, cv::noArray(), window_, settings_.lk_levels, criteria_);
  // The points LK kept and that stayed in the image. LK tracks each point on
  // its own, so checking only these gives the same answer as checking all.
  for (std::size_t i = 0; i < reference_points_.size(); ++i) {
    if (status_[i] == 0 || !inside(tracked_points_[i], image_size)) continue;
    from_.push_back(reference_points_[i]);
    to_.push_back(tracked_points_[i]);
    sources_.push_back(static_cast<int>(i));
  }
  if (settings_.fb_max_error_px <= 0.0 || from_.empty()) return;

  // Tracking back from where each point landed must return to its start;
  // occlusions and aperture slips fail this check where LK's own status
  // does not.
  back_points_.assign(from_.begin(), from_.end());
  cv::calcOpticalFlowPyrLK(current_pyramid_, reference_pyramid_, to_, back_points_, back_status_,
                           cv::noArray(), window_, settings_.lk_levels, criteria_,
                           cv::OPTFLOW_USE_INITIAL_FLOW);
  const auto max_back_error = static_cast<float>(settings_.fb_max_error_px);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < from_.size(); ++i) {
    if (back_status_[i] == 0 || cv::norm(back_points_[i] - from_[i]) > max_back_error) continue;
    from_[kept] = from_[i];
    to_[kept] = to_[i];
    sources_[kept] = sources_[i];
    ++kept;
  }
  from_.resize(kept);
  to_.resize(kept);
  sources_.resize(kept);
}

void FeatureTracker::top_up(const cv::Mat& gray) {
  const auto wanted = static_cast<std::size_t>(settings_.max_corners);
  if (reference_points_.size() >= wanted) return;

  cv::FAST(gray, keypoints_, fast_threshold_, true);
  adapt_fast_threshold(keypoints_.size(), wanted);
  std::sort(keypoints_.begin(), keypoints_.end(),
            [](const cv::KeyPoint& a, const cv::KeyPoint& b) { return a.response > b.response; });

  // One corner per grid cell spreads the points, which the expansion fit
  // needs: scale is measured from distances between points.
  const double cell = point_spacing_px(gray.size());
  const int columns = static_cast<int>(std::ceil(gray.cols / cell));
  const int rows = static_cast<int>(std::ceil(gray.rows / cell));
  occupied_cells_.assign(static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows), 0);
  const auto cell_of = [&](const cv::Point2f& point) {
    const int column = std::clamp(static_cast<int>(point.x / cell), 0, columns - 1);
    const int row = std::clamp(static_cast<int>(point.y / cell), 0, rows - 1);
    return (static_cast<std::size_t>(row) * static_cast<std::size_t>(columns)) +
           static_cast<std::size_t>(column);
  };
  for (const cv::Point2f& point : reference_points_) occupied_cells_[cell_of(point)] = 1;
  for (const cv::KeyPoint& keypoint : keypoints_) {
    if (reference_points_.size() >= wanted) break;
    const std::size_t index = cell_of(keypoint.pt);
    if (occupied_cells_[index] != 0) continue;
    occupied_cells_[index] = 1;
    reference_points_.push_back(keypoint.pt);
  }
}

double FeatureTracker::point_spacing_px(const cv::Size& image_size) const noexcept {
  return std::max(4.0, std::sqrt(static_cast<double>(image_size.area()) /
                                 (kCellsPerCorner * settings_.max_corners)));
}

void FeatureTracker::adapt_fast_threshold(std::size_t raw_detections, std::size_t wanted) {
  // Aim for a few times more raw corners than needed, so the grid can choose;
  // far more only costs sorting time, far fewer leaves cells empty.
  if (raw_detections < 2 * wanted) {
    fast_threshold_ = std::max(kFastThresholdMin, fast_threshold_ * 4 / 5);
  } else if (raw_detections > 10 * wanted) {
    fast_threshold_ = std::min(kFastThresholdMax, fast_threshold_ * 5 / 4 + 1);
  }
}

}  // namespace monocle::agents::optical_flow
