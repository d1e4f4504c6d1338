#include "expanding_regions.hpp"

#include <monocle/plugins/common/median.hpp>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace monocle::agents::optical_flow {
namespace {

constexpr int kRansacIterations = 500;
constexpr double kRansacConfidence = 0.995;
constexpr int kRefineIterations = 10;
constexpr double kMinFixedPointDeterminant = 1e-8;
// Grid cells are this many point spacings wide: neighbouring tracked points
// then share or touch cells, so one object is one connected patch.
constexpr double kCellsPerSpacing = 2.0;
// Trimming the least-squares fit: members off it by more than kTrimMedians
// median residuals (and kTrimFloorPx, tracking noise) are dropped.
constexpr int kTrimRounds = 3;
constexpr double kTrimMedians = 2.5;
constexpr double kTrimFloorPx = 0.3;
// Pairs closer than this many grid cells measure their distance ratio with
// too much tracking noise.
constexpr double kMinPairSpacings = 0.5;

// Least-squares similarity q = [a -b; b a] p + t over the members: exact for
// the scale of one rigid, fronto-parallel patch, and unbiased by the other
// regions' points, which RANSAC's model was refined with as well.
Similarity least_squares_similarity(const std::vector<cv::Point2f>& from,
                                    const std::vector<cv::Point2f>& to,
                                    const std::vector<int>& members) {
  cv::Point2d mean_from(0.0, 0.0);
  cv::Point2d mean_to(0.0, 0.0);
  for (const int i : members) {
    mean_from += cv::Point2d(from[static_cast<std::size_t>(i)]);
    mean_to += cv::Point2d(to[static_cast<std::size_t>(i)]);
  }
  const auto count = static_cast<double>(members.size());
  mean_from *= 1.0 / count;
  mean_to *= 1.0 / count;
  double spread = 0.0;
  double along = 0.0;
  double across = 0.0;
  for (const int i : members) {
    const cv::Point2d p = cv::Point2d(from[static_cast<std::size_t>(i)]) - mean_from;
    const cv::Point2d q = cv::Point2d(to[static_cast<std::size_t>(i)]) - mean_to;
    spread += p.dot(p);
    along += p.x * q.x + p.y * q.y;
    across += p.x * q.y - p.y * q.x;
  }
  Similarity similarity;
  if (spread <= 0.0) return similarity;
  similarity.a = along / spread;
  similarity.b = across / spread;
  similarity.t = mean_to - cv::Point2d(similarity.a * mean_from.x - similarity.b * mean_from.y,
                                       similarity.b * mean_from.x + similarity.a * mean_from.y);
  return similarity;
}

double residual_px(const Similarity& s, const cv::Point2f& from, const cv::Point2f& to) {
  const cv::Point2d predicted(s.a * from.x - s.b * from.y + s.t.x,
                              s.b * from.x + s.a * from.y + s.t.y);
  return cv::norm(predicted - cv::Point2d(to));
}

std::optional<cv::Point2d> fixed_point(const Similarity& s) {
  // (I - A) p = t with I - A = [1-a b; -b 1-a].
  const double determinant = (1.0 - s.a) * (1.0 - s.a) + s.b * s.b;
  if (determinant <= kMinFixedPointDeterminant) return std::nullopt;
  return cv::Point2d(((1.0 - s.a) * s.t.x - s.b * s.t.y) / determinant,
                     (s.b * s.t.x + (1.0 - s.a) * s.t.y) / determinant);
}

}  // namespace

int ExpandingRegionFinder::Grid::cell_of(const cv::Point2f& point) const {
  const int column = std::clamp(static_cast<int>(point.x / cell_px), 0, columns - 1);
  const int row = std::clamp(static_cast<int>(point.y / cell_px), 0, rows - 1);
  return row * columns + column;
}

const std::vector<ExpandingRegion>& ExpandingRegionFinder::find(
    const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to, double dt_s,
    const cv::Size& image_size, double spacing_px) {
  regions_.clear();
  explained_ = 0;
  from_ = &from;
  to_ = &to;
  const std::size_t pairs = std::min(from.size(), to.size());
  if (!(dt_s > 0.0) || static_cast<int>(pairs) < settings_.min_region_points) return regions_;

  // The tracker spreads points at `spacing_px` at best; fewer points than it
  // aims for lie further apart, and must still touch to be one patch.
  const double actual_spacing =
      std::sqrt(static_cast<double>(image_size.area()) / static_cast<double>(pairs));
  Grid grid;
  grid.cell_px = std::max(4.0, kCellsPerSpacing * std::max(spacing_px, actual_spacing));
  grid.columns = std::max(1, static_cast<int>(std::ceil(image_size.width / grid.cell_px)));
  grid.rows = std::max(1, static_cast<int>(std::ceil(image_size.height / grid.cell_px)));

  taken_.assign(pairs, 0);
  for (int attempt = 0; attempt < settings_.max_regions; ++attempt) {
    remaining_.clear();
    fit_from_.clear();
    fit_to_.clear();
    for (std::size_t i = 0; i < pairs; ++i) {
      if (taken_[i] != 0) continue;
      remaining_.push_back(static_cast<int>(i));
      fit_from_.push_back(from[i]);
      fit_to_.push_back(to[i]);
    }
    if (static_cast<int>(remaining_.size()) < settings_.min_region_points) break;
    const cv::Mat model = cv::estimateAffinePartial2D(
        fit_from_, fit_to_, mask_, cv::RANSAC, settings_.ransac_threshold_px, kRansacIterations,
        kRansacConfidence, kRefineIterations);
    if (model.empty()) break;
    inliers_.clear();
    for (std::size_t k = 0; k < remaining_.size(); ++k) {
      if (mask_[k] != 0) inliers_.push_back(remaining_[k]);
    }
    if (static_cast<int>(inliers_.size()) < settings_.min_region_points) break;
    // Every inlier leaves the pool, connected or not: they share this motion,
    // and a scattered remainder must not seed a later region.
    for (const int i : inliers_) taken_[static_cast<std::size_t>(i)] = 1;
    connected_members(grid, inliers_);
    if (static_cast<int>(members_.size()) < settings_.min_region_points) continue;
    regions_.push_back(describe(grid, dt_s, image_size));
    explained_ += static_cast<int>(inliers_.size());
  }
  return regions_;
}

void ExpandingRegionFinder::connected_members(const Grid& grid, const std::vector<int>& inliers) {
  occupied_.create(grid.rows, grid.columns, CV_8U);
  occupied_.setTo(0);
  for (const int i : inliers) {
    const int cell = grid.cell_of((*to_)[static_cast<std::size_t>(i)]);
    occupied_.at<std::uint8_t>(cell / grid.columns, cell % grid.columns) = 1;
  }
  const int count =
      cv::connectedComponentsWithStats(occupied_, labels_, stats_, centroids_, 8, CV_32S);
  // The patch with the most inliers (label 0 is the empty background).
  // Room for the most any frame can need (a patch per cell; every tracked
  // point a member), so neither buffer grows once warm.
  per_label_.reserve(static_cast<std::size_t>(grid.rows) * static_cast<std::size_t>(grid.columns) +
                     1);
  members_.reserve(to_->size());
  std::vector<int>& per_label = per_label_;
  per_label.assign(static_cast<std::size_t>(count), 0);
  for (const int i : inliers) {
    const int cell = grid.cell_of((*to_)[static_cast<std::size_t>(i)]);
    ++per_label[static_cast<std::size_t>(
        labels_.at<int>(cell / grid.columns, cell % grid.columns))];
  }
  per_label[0] = 0;
  const auto best =
      static_cast<int>(std::max_element(per_label.begin(), per_label.end()) - per_label.begin());
  members_.clear();
  for (const int i : inliers) {
    const int cell = grid.cell_of((*to_)[static_cast<std::size_t>(i)]);
    if (labels_.at<int>(cell / grid.columns, cell % grid.columns) == best) members_.push_back(i);
  }
  // Keep only the chosen patch's cells for describe()'s on-path test.
  occupied_ = labels_ == best;
}

double ExpandingRegionFinder::median_distance_ratio(double min_distance_px) {
  // The camera TTC of the SFND course: the median over pairs of members of
  // their distance now over their distance then. Translation and rotation
  // leave distances unchanged, and the median ignores the few pairs with an
  // outline point or a slipped track.
  ratios_.clear();
  for (std::size_t m = 0; m < members_.size(); ++m) {
    const auto i = static_cast<std::size_t>(members_[m]);
    for (std::size_t n = m + 1; n < members_.size(); ++n) {
      const auto j = static_cast<std::size_t>(members_[n]);
      const double before = cv::norm((*from_)[i] - (*from_)[j]);
      if (before < min_distance_px) continue;
      ratios_.push_back(cv::norm((*to_)[i] - (*to_)[j]) / before);
    }
  }
  if (ratios_.empty()) return 1.0;
  return plugins::common::median_of(ratios_);
}

Similarity ExpandingRegionFinder::trimmed_fit() {
  // Points on an object's outline track partly its background (the LK window
  // straddles both) and pull the scale towards the background's; they still
  // pass RANSAC's tolerance. A few rounds of dropping the members well off
  // the least-squares fit remove them.
  Similarity similarity = least_squares_similarity(*from_, *to_, members_);
  for (int round = 0; round < kTrimRounds; ++round) {
    residuals_.clear();
    for (const int i : members_) {
      residuals_.push_back(residual_px(similarity, (*from_)[static_cast<std::size_t>(i)],
                                       (*to_)[static_cast<std::size_t>(i)]));
    }
    sorted_residuals_ = residuals_;
    const double limit =
        std::max(kTrimFloorPx, kTrimMedians * plugins::common::median_of(sorted_residuals_));
    trimmed_.clear();
    for (std::size_t k = 0; k < members_.size(); ++k) {
      if (residuals_[k] <= limit) trimmed_.push_back(members_[k]);
    }
    if (trimmed_.size() == members_.size() ||
        static_cast<int>(trimmed_.size()) < settings_.min_region_points) {
      break;
    }
    std::swap(members_, trimmed_);
    similarity = least_squares_similarity(*from_, *to_, members_);
  }
  return similarity;
}

ExpandingRegion ExpandingRegionFinder::describe(const Grid& grid, double dt_s,
                                                const cv::Size& image_size) {
  const Similarity similarity = trimmed_fit();
  ExpandingRegion region;
  region.scale = median_distance_ratio(grid.cell_px * kMinPairSpacings);
  region.rotation_rad = std::atan2(similarity.b, similarity.a);
  region.ttc_s = ttc_from_scale(region.scale, dt_s, settings_.max_ttc_s);
  region.focus_of_expansion = fixed_point(similarity);
  region.members = static_cast<int>(members_.size());

  float left = std::numeric_limits<float>::max();
  float top = left;
  float right = std::numeric_limits<float>::lowest();
  float bottom = right;
  for (const int i : members_) {
    const cv::Point2f& point = (*to_)[static_cast<std::size_t>(i)];
    left = std::min(left, point.x);
    right = std::max(right, point.x);
    top = std::min(top, point.y);
    bottom = std::max(bottom, point.y);
  }
  // Points are corners inside the object; half a cell of margin reaches its edge.
  const auto margin = static_cast<float>(0.25 * grid.cell_px);
  const cv::Rect box(cv::Point(static_cast<int>(std::floor(left - margin)),
                               static_cast<int>(std::floor(top - margin))),
                     cv::Point(static_cast<int>(std::ceil(right + margin)),
                               static_cast<int>(std::ceil(bottom + margin))));
  region.box = box & cv::Rect(cv::Point(0, 0), image_size);

  // On the path: the FOE is in view, inside the box, and on (or next to) a
  // cell of the patch itself.
  if (region.focus_of_expansion.has_value()) {
    const cv::Point2d foe = *region.focus_of_expansion;
    const bool in_box = foe.x >= region.box.x && foe.y >= region.box.y &&
                        foe.x <= region.box.x + region.box.width &&
                        foe.y <= region.box.y + region.box.height;
    region.foe_in_view = cv::Rect2d(0.0, 0.0, image_size.width, image_size.height).contains(foe);
    if (in_box) {
      const int column = static_cast<int>(foe.x / grid.cell_px);
      const int row = static_cast<int>(foe.y / grid.cell_px);
      for (int dy = -1; dy <= 1 && !region.on_path; ++dy) {
        for (int dx = -1; dx <= 1 && !region.on_path; ++dx) {
          const int r = row + dy;
          const int c = column + dx;
          if (r < 0 || c < 0 || r >= grid.rows || c >= grid.columns) continue;
          region.on_path = occupied_.at<std::uint8_t>(r, c) != 0;
        }
      }
    }
  }
  return region;
}

const ExpandingRegion* nearest_on_path(const std::vector<ExpandingRegion>& regions) {
  const ExpandingRegion* nearest = nullptr;
  for (const ExpandingRegion& region : regions) {
    if (!region.on_path) continue;
    // An infinite TTC (not approaching) loses to any finite one; among equals
    // the earlier, better supported region stays.
    if (nearest == nullptr || region.ttc_s < nearest->ttc_s) nearest = &region;
  }
  if (nearest == nullptr && !regions.empty() && regions.front().foe_in_view) {
    nearest = &regions.front();
  }
  return nearest;
}

}  // namespace monocle::agents::optical_flow
