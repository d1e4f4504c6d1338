#include "low_variation_region.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace monocle::agents::appearance_variation {

namespace {

constexpr int kNotPlain = 0;
constexpr int kUnvisited = 1;
constexpr int kFirstSurface = 2;
// Two cells of one surface have gradient energies within this ratio (after
// adding kGradientFloor to both, so that two nearly flat cells always match):
// a wall's noise is alike everywhere, a texture's is not.
constexpr double kGradientRatio = 2.5;
constexpr double kGradientFloor = 0.3;
// Sobel's 3x3 kernels sum to 8 per unit gray step: divide so that the
// magnitude reads in gray levels per pixel.
constexpr double kSobelNorm = 1.0 / 8.0;

}  // namespace

void gradient_magnitude(const cv::Mat& gray, cv::Mat& dx, cv::Mat& dy, cv::Mat& magnitude) {
  cv::Sobel(gray, dx, CV_32F, 1, 0, 3, kSobelNorm);
  cv::Sobel(gray, dy, CV_32F, 0, 1, 3, kSobelNorm);
  cv::magnitude(dx, dy, magnitude);
}

LowVariationRegionFinder::LowVariationRegionFinder(int columns, int rows, int bins,
                                                   PlainCellRule rule)
    : columns_(columns),
      rows_(rows),
      rule_(rule),
      statistics_(columns, rows, bins),
      cell_means_(rows, columns, CV_32FC1),
      cell_gradient_(rows, columns, CV_32FC1),
      central_mask_(rows, columns, CV_8UC1),
      labels_(rows, columns, CV_32SC1),
      surface_mask_(rows, columns, CV_8UC1, cv::Scalar(0)) {}

cv::Rect LowVariationRegionFinder::cell_rect(const cv::Size& image, int column, int row) const {
  const int x0 = column * image.width / columns_;
  const int x1 = (column + 1) * image.width / columns_;
  const int y0 = row * image.height / rows_;
  const int y1 = (row + 1) * image.height / rows_;
  return {x0, y0, x1 - x0, y1 - y0};
}

bool LowVariationRegionFinder::is_central(const cv::Rect& cell, const cv::Rect& central) {
  return 2 * (cell & central).area() >= cell.area();
}

bool LowVariationRegionFinder::is_plain(int column, int row) const {
  return labels_.at<int>(row, column) != kNotPlain;
}

bool LowVariationRegionFinder::is_central_column(int column) const {
  for (int row = 0; row < rows_; ++row) {
    if (central_mask_.at<uint8_t>(row, column) != 0) return true;
  }
  return false;
}

void LowVariationRegionFinder::grow(int column, int row, int label, cv::Rect& cells, int& area) {
  std::vector<cv::Point>& queue = grow_queue_;  // kept: no allocation once warm
  queue.assign(1, cv::Point(column, row));
  labels_.at<int>(row, column) = label;
  int x0 = column;
  int x1 = column;
  int y0 = row;
  int y1 = row;
  area = 0;
  for (size_t next = 0; next < queue.size(); ++next) {
    const cv::Point at = queue[next];
    ++area;
    x0 = std::min(x0, at.x);
    x1 = std::max(x1, at.x);
    y0 = std::min(y0, at.y);
    y1 = std::max(y1, at.y);
    const double mean = cell_means_.at<float>(at);
    const double gradient = cell_gradient_.at<float>(at) + kGradientFloor;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const cv::Point to(at.x + dx, at.y + dy);
        if (to.x < 0 || to.y < 0 || to.x >= columns_ || to.y >= rows_) continue;
        if (labels_.at<int>(to) != kUnvisited) continue;
        const double other = cell_gradient_.at<float>(to) + kGradientFloor;
        const bool alike_gray =
            std::fabs(cell_means_.at<float>(to) - mean) <= rule_.surface_step_gray;
        const bool alike_texture =
            std::max(gradient, other) <= kGradientRatio * std::min(gradient, other);
        if (!alike_gray || !alike_texture) continue;
        labels_.at<int>(to) = label;
        queue.push_back(to);
      }
    }
  }
  cells = cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
}

std::optional<LowVariationArea> LowVariationRegionFinder::find(const cv::Mat& gray,
                                                               const cv::Rect& central) {
  low_cells_ = 0;
  surface_mask_.setTo(0);
  if (gray.cols < columns_ || gray.rows < rows_) return std::nullopt;
  gradient_magnitude(gray, dx_, dy_, gradient_);
  statistics_.compute(gray, gradient_);
  int central_total = 0;
  for (int row = 0; row < rows_; ++row) {
    for (int column = 0; column < columns_; ++column) {
      const cv::Rect cell = cell_rect(gray.size(), column, row);
      cell_means_.at<float>(row, column) = static_cast<float>(statistics_.mean_gray(column, row));
      const double gradient = statistics_.mean_gradient(column, row);
      cell_gradient_.at<float>(row, column) = static_cast<float>(gradient);
      const bool central_cell = is_central(cell, central);
      central_mask_.at<uint8_t>(row, column) = central_cell ? 1 : 0;
      central_total += central_cell ? 1 : 0;
      const bool plain = gradient < rule_.gradient_threshold_gray &&
                         statistics_.entropy_bits(column, row) < rule_.entropy_threshold_bits;
      labels_.at<int>(row, column) = plain ? kUnvisited : kNotPlain;
      low_cells_ += plain ? 1 : 0;
    }
  }
  if (low_cells_ == 0 || central_total == 0) return std::nullopt;

  // Grow one surface from every central plain cell not yet reached; keep
  // the one with most central cells.
  std::optional<LowVariationArea> best;
  int best_label = 0;
  int next_label = kFirstSurface;
  for (int row = 0; row < rows_; ++row) {
    for (int column = 0; column < columns_; ++column) {
      if (central_mask_.at<uint8_t>(row, column) == 0 ||
          labels_.at<int>(row, column) != kUnvisited) {
        continue;
      }
      cv::Rect cells;
      int area = 0;
      grow(column, row, next_label, cells, area);
      const cv::Mat members = labels_ == next_label;
      const int central_cells = cv::countNonZero(members & (central_mask_ != 0));
      if (!best.has_value() || central_cells > best->central_cells) {
        const cv::Rect first = cell_rect(gray.size(), cells.x, cells.y);
        const cv::Rect last =
            cell_rect(gray.size(), cells.x + cells.width - 1, cells.y + cells.height - 1);
        best = LowVariationArea{first | last,
                                cells,
                                area,
                                central_cells,
                                static_cast<double>(central_cells) / central_total,
                                cv::mean(cell_means_, members)[0]};
        best_label = next_label;
      }
      ++next_label;
    }
  }
  if (best.has_value()) surface_mask_ = labels_ == best_label;
  return best;
}

}  // namespace monocle::agents::appearance_variation
