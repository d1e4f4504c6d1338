// Per-cell statistics of the working image in one pass: each cell's mean
// gray level, mean gradient magnitude and gray-level entropy.
//
// The grid's cells are those of LowVariationRegionFinder::cell_rect (column
// c covers x in [c*W/C, (c+1)*W/C)). Computed cell by cell with cv::mean and
// cv::calcHist this was three OpenCV calls (and a histogram) per cell, 192
// cells a frame; one scan of the image accumulates the same sums and the
// same histogram counts, so the results are those of the per-cell calls
// (tests/unit/test_cell_statistics.cpp checks it against them), for a
// fraction of the cost (bench/bench_cell_statistics.cpp).
#ifndef MONOCLE_APPEARANCE_VARIATION_CELL_STATISTICS_HPP
#define MONOCLE_APPEARANCE_VARIATION_CELL_STATISTICS_HPP

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace monocle::agents::appearance_variation {

class CellStatistics {
 public:
  // A grid of `columns` x `rows` cells, gray histograms of `bins` equal
  // bins over 0..255 (as GrayEntropy). Buffers are sized on the first
  // compute() for an image size and reused after.
  CellStatistics(int columns, int rows, int bins);

  // Fills the statistics of every cell of `gray` (CV_8UC1) and `gradient`
  // (CV_32FC1, same size). The image must have at least one pixel per cell.
  void compute(const cv::Mat& gray, const cv::Mat& gradient);

  // The last compute()'s results for cell (column, row).
  [[nodiscard]] double mean_gray(int column, int row) const noexcept;
  [[nodiscard]] double mean_gradient(int column, int row) const noexcept;
  [[nodiscard]] double entropy_bits(int column, int row) const;

 private:
  [[nodiscard]] size_t cell(int column, int row) const noexcept {
    return static_cast<size_t>(row) * static_cast<size_t>(columns_) + static_cast<size_t>(column);
  }
  void index_image(const cv::Size& size);

  int columns_;
  int rows_;
  int bins_;
  cv::Size indexed_;                  // the image size the tables below are for
  std::vector<int> column_of_x_;      // cell column of each image column
  std::vector<int> row_of_y_;         // cell row of each image row
  std::vector<uint8_t> bin_of_;       // histogram bin of each gray level
  std::vector<uint64_t> pixels_;      // per cell
  std::vector<uint64_t> gray_sum_;    // per cell
  std::vector<double> gradient_sum_;  // per cell
  std::vector<uint32_t> counts_;      // per cell, bins_ each
};

}  // namespace monocle::agents::appearance_variation

#endif
