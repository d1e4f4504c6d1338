// Where in the image is the plain surface?
//
// The working image is cut into a grid of cells. A cell is plain when its
// gray entropy is below the threshold *and* its mean gradient magnitude is
// below a small number of gray levels per pixel: a plain surface is flat in
// gray level, whereas hazy or over-exposed foliage has a low entropy (its
// histogram is narrow) but is still full of small edges. Neighbouring plain
// cells belong to one surface when their mean gray levels differ by at most
// a step (a wall's shading changes slowly; the flat patches of a cluttered
// scene jump) and their gradient energies are alike. The answer is the
// surface covering most of the central region the robot heads into: a wall
// ahead fills the centre, a plain patch off to one side is not in the way.
#ifndef MONOCLE_APPEARANCE_VARIATION_LOW_VARIATION_REGION_HPP
#define MONOCLE_APPEARANCE_VARIATION_LOW_VARIATION_REGION_HPP

#include "cell_statistics.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace monocle::agents::appearance_variation {

struct LowVariationArea {
  cv::Rect box;           // working-image pixels
  cv::Rect cell_box;      // the same in cells
  int cells = 0;          // cells in the chosen surface
  int central_cells = 0;  // of which in the central region
  // central_cells / all cells of the central region: how much of the way
  // ahead is one plain surface.
  double central_share = 0.0;
  double mean_gray = 0.0;  // over the surface's cells
};

struct PlainCellRule {
  double entropy_threshold_bits = 3.0;
  double gradient_threshold_gray = 0.7;  // mean |gradient|, gray per working px
  double surface_step_gray = 12.0;       // largest mean step between neighbours
};

// The gradient magnitude the finder judges cells by, in gray levels per
// working pixel (3x3 Sobel, normalised), into `magnitude` (CV_32F); `dx` and
// `dy` are scratch buffers kept by the caller so a frame allocates nothing.
void gradient_magnitude(const cv::Mat& gray, cv::Mat& dx, cv::Mat& dy, cv::Mat& magnitude);

class LowVariationRegionFinder {
 public:
  // `bins`: the cells' gray histograms (as the agent's GrayEntropy).
  LowVariationRegionFinder(int columns, int rows, int bins, PlainCellRule rule);

  // `central` is the central region in working pixels; a cell belongs to it
  // when at least half of the cell lies inside. Returns the chosen surface,
  // or nullopt when no plain cell lies in the central region.
  [[nodiscard]] std::optional<LowVariationArea> find(const cv::Mat& gray, const cv::Rect& central);

  // Plain cells in the whole grid at the last find() (diagnostic).
  [[nodiscard]] int low_cell_count() const noexcept { return low_cells_; }
  // Cells of the surface last returned by find(): rows x columns, 1 = in it.
  [[nodiscard]] const cv::Mat& surface_mask() const noexcept { return surface_mask_; }
  // Whether the cell (column, row) was plain at the last find().
  [[nodiscard]] bool is_plain(int column, int row) const;
  [[nodiscard]] bool is_central_column(int column) const;
  [[nodiscard]] int columns() const noexcept { return columns_; }
  [[nodiscard]] int rows() const noexcept { return rows_; }
  // The pixels of cell (column, row) in an image of `image` size.
  [[nodiscard]] cv::Rect cell_rect(const cv::Size& image, int column, int row) const;

 private:
  [[nodiscard]] static bool is_central(const cv::Rect& cell, const cv::Rect& central);
  // Keeps only the 4-neighbour links between plain cells whose gradient
  // energies are alike, by cutting the others in the flood mask.
  void grow(int column, int row, int label, cv::Rect& cells, int& area);

  int columns_;
  int rows_;
  PlainCellRule rule_;
  CellStatistics statistics_;  // every cell's mean, gradient and entropy, in one pass
  cv::Mat dx_;                 // working image gradients, CV_32F (reused)
  cv::Mat dy_;
  cv::Mat gradient_;                   // working image gradient magnitude, CV_32F
  cv::Mat cell_means_;                 // rows_ x columns_, CV_32F
  std::vector<cv::Point> grow_queue_;  // grow()'s work list
  cv::Mat cell_gradient_;              // rows_ x columns_, CV_32F, mean |gradient|
  cv::Mat central_mask_;               // rows_ x columns_, 1 = central cell
  // rows_ x columns_: 0 = not plain, 1 = plain not yet reached, >= 2 = the
  // surface it was grown into.
  cv::Mat labels_;
  cv::Mat surface_mask_;  // rows_ x columns_, CV_8U
  int low_cells_ = 0;
};

}  // namespace monocle::agents::appearance_variation

#endif
