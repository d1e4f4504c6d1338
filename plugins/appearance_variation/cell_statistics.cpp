#include "cell_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace monocle::agents::appearance_variation {

CellStatistics::CellStatistics(int columns, int rows, int bins)
    : columns_(columns), rows_(rows), bins_(bins) {
  if (columns < 1 || rows < 1) throw std::invalid_argument("cell grid must be at least 1x1");
  if (bins < 2 || bins > 256) throw std::invalid_argument("histogram bins must be in 2..256");
  const auto cells = static_cast<size_t>(columns) * static_cast<size_t>(rows);
  pixels_.resize(cells);
  gray_sum_.resize(cells);
  gradient_sum_.resize(cells);
  counts_.resize(cells * static_cast<size_t>(bins));
  // cv::calcHist's bin for an 8-bit level with a uniform 0..256 range:
  // cvFloor(level * bins / 256), computed the same way (in double).
  bin_of_.resize(256);
  const double scale = static_cast<double>(bins) / 256.0;
  for (int level = 0; level < 256; ++level) {
    bin_of_[static_cast<size_t>(level)] =
        static_cast<uint8_t>(std::min(bins - 1, cvFloor(level * scale)));
  }
}

void CellStatistics::index_image(const cv::Size& size) {
  column_of_x_.resize(static_cast<size_t>(size.width));
  for (int column = 0; column < columns_; ++column) {
    const int x0 = column * size.width / columns_;
    const int x1 = (column + 1) * size.width / columns_;
    for (int x = x0; x < x1; ++x) column_of_x_[static_cast<size_t>(x)] = column;
  }
  row_of_y_.resize(static_cast<size_t>(size.height));
  for (int row = 0; row < rows_; ++row) {
    const int y0 = row * size.height / rows_;
    const int y1 = (row + 1) * size.height / rows_;
    for (int y = y0; y < y1; ++y) row_of_y_[static_cast<size_t>(y)] = row;
  }
  indexed_ = size;
}

void CellStatistics::compute(const cv::Mat& gray, const cv::Mat& gradient) {
  CV_Assert(gray.type() == CV_8UC1 && gradient.type() == CV_32FC1 &&
            gray.size() == gradient.size() && gray.cols >= columns_ && gray.rows >= rows_);
  if (gray.size() != indexed_) index_image(gray.size());
  std::fill(pixels_.begin(), pixels_.end(), 0);
  std::fill(gray_sum_.begin(), gray_sum_.end(), 0);
  std::fill(gradient_sum_.begin(), gradient_sum_.end(), 0.0);
  std::fill(counts_.begin(), counts_.end(), 0U);
  const auto bins = static_cast<size_t>(bins_);
  for (int y = 0; y < gray.rows; ++y) {
    const auto* levels = gray.ptr<uint8_t>(y);
    const auto* gradients = gradient.ptr<float>(y);
    const size_t first_cell = cell(0, row_of_y_[static_cast<size_t>(y)]);
    for (int x = 0; x < gray.cols; ++x) {
      const size_t at = first_cell + static_cast<size_t>(column_of_x_[static_cast<size_t>(x)]);
      const uint8_t level = levels[x];
      ++pixels_[at];
      gray_sum_[at] += level;
      gradient_sum_[at] += static_cast<double>(gradients[x]);
      ++counts_[at * bins + bin_of_[level]];
    }
  }
}

// As cv::mean: the sum times the reciprocal of the count.
double CellStatistics::mean_gray(int column, int row) const noexcept {
  const size_t at = cell(column, row);
  return static_cast<double>(gray_sum_[at]) * (1.0 / static_cast<double>(pixels_[at]));
}

double CellStatistics::mean_gradient(int column, int row) const noexcept {
  const size_t at = cell(column, row);
  return gradient_sum_[at] * (1.0 / static_cast<double>(pixels_[at]));
}

// As plugins::common::shannon_entropy_bits, term by term in bin order.
double CellStatistics::entropy_bits(int column, int row) const {
  const size_t first = cell(column, row) * static_cast<size_t>(bins_);
  double total = 0.0;
  for (int bin = 0; bin < bins_; ++bin) total += counts_[first + static_cast<size_t>(bin)];
  if (total <= 0.0) return 0.0;
  double entropy = 0.0;
  for (int bin = 0; bin < bins_; ++bin) {
    const uint32_t count = counts_[first + static_cast<size_t>(bin)];
    if (count == 0) continue;
    const double p = static_cast<double>(count) / total;
    entropy -= p * std::log2(p);
  }
  return entropy;
}

}  // namespace monocle::agents::appearance_variation
