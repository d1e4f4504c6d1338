#include "low_variation_region.hpp"

#include <opencv2/imgproc.hpp>

namespace monocle::agents::appearance_variation {

namespace {

constexpr uint8_t kBarrier = 1;
constexpr int kFirstSurface = 2;
constexpr int kLastSurface = 255;  // floodFill mask labels are 8-bit

}  // namespace

LowVariationRegionFinder::LowVariationRegionFinder(int columns, int rows, double surface_step)
    : columns_(columns),
      rows_(rows),
      surface_step_(surface_step),
      cell_means_(rows, columns, CV_32FC1),
      central_mask_(rows, columns, CV_8UC1),
      surface_labels_(rows + 2, columns + 2, CV_8UC1) {}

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

std::optional<LowVariationArea> LowVariationRegionFinder::find(
    const cv::Mat& gray, plugins::common::GrayEntropy& entropy, double threshold_bits,
    const cv::Rect& central) {
  low_cells_ = 0;
  if (gray.cols < columns_ || gray.rows < rows_) return std::nullopt;
  surface_labels_.setTo(kBarrier);
  int central_total = 0;
  for (int row = 0; row < rows_; ++row) {
    for (int column = 0; column < columns_; ++column) {
      const cv::Rect cell = cell_rect(gray.size(), column, row);
      const cv::Mat pixels = gray(cell);
      cell_means_.at<float>(row, column) = static_cast<float>(cv::mean(pixels)[0]);
      const bool central_cell = is_central(cell, central);
      central_mask_.at<uint8_t>(row, column) = central_cell ? 1 : 0;
      central_total += central_cell ? 1 : 0;
      if (entropy.bits(pixels) < threshold_bits) {
        surface_labels_.at<uint8_t>(row + 1, column + 1) = 0;
        ++low_cells_;
      }
    }
  }
  if (low_cells_ == 0 || central_total == 0) return std::nullopt;

  // Grow one surface from every central low cell not yet reached; keep the
  // one with most central cells.
  std::optional<LowVariationArea> best;
  int next_label = kFirstSurface;
  const cv::Scalar step(surface_step_);
  for (int row = 0; row < rows_ && next_label <= kLastSurface; ++row) {
    for (int column = 0; column < columns_ && next_label <= kLastSurface; ++column) {
      if (central_mask_.at<uint8_t>(row, column) == 0 ||
          surface_labels_.at<uint8_t>(row + 1, column + 1) != 0) {
        continue;
      }
      cv::Rect cells;
      const int flags = 8 | cv::FLOODFILL_MASK_ONLY | (next_label << 8);
      const int area = cv::floodFill(cell_means_, surface_labels_, cv::Point(column, row),
                                     cv::Scalar(), &cells, step, step, flags);
      // Central cells of this surface: its labels over the central mask.
      const cv::Mat labels = surface_labels_(cv::Rect(1, 1, columns_, rows_));
      const int central_cells = cv::countNonZero((labels == next_label) & (central_mask_ != 0));
      if (!best.has_value() || central_cells > best->central_cells) {
        const cv::Rect first = cell_rect(gray.size(), cells.x, cells.y);
        const cv::Rect last =
            cell_rect(gray.size(), cells.x + cells.width - 1, cells.y + cells.height - 1);
        best = LowVariationArea{first | last, area, central_cells,
                                static_cast<double>(central_cells) / central_total};
      }
      ++next_label;
    }
  }
  return best;
}

}  // namespace monocle::agents::appearance_variation
