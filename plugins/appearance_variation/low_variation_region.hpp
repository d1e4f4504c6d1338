// Where in the image is the low-variation (low entropy) surface?
//
// The working image is cut into a grid of cells; a cell is "low variation"
// when its own gray entropy is below the threshold. Neighbouring low cells
// belong to one surface when their mean gray levels differ by at most a
// step (a wall's shading changes slowly; the flat patches of a cluttered
// scene jump). The answer is the surface that covers most of the central
// region the robot heads into: a wall ahead fills the centre, whereas a
// plain patch off to one side is not where the robot goes.
#ifndef MONOCLE_APPEARANCE_VARIATION_LOW_VARIATION_REGION_HPP
#define MONOCLE_APPEARANCE_VARIATION_LOW_VARIATION_REGION_HPP

#include <monocle/plugins/common/entropy.hpp>

#include <opencv2/core.hpp>

#include <optional>

namespace monocle::agents::appearance_variation {

struct LowVariationArea {
  cv::Rect box;           // working-image pixels
  int cells = 0;          // cells in the chosen surface
  int central_cells = 0;  // of which in the central region
  // central_cells / all cells of the central region: how much of the way
  // ahead is one plain surface.
  double central_share = 0.0;
};

class LowVariationRegionFinder {
 public:
  // `surface_step` is the largest mean gray difference between neighbouring
  // cells of one surface.
  LowVariationRegionFinder(int columns, int rows, double surface_step);

  // `central` is the central region in working pixels; a cell belongs to it
  // when at least half of the cell lies inside. Returns the chosen surface,
  // or nullopt when no low cell lies in the central region.
  [[nodiscard]] std::optional<LowVariationArea> find(const cv::Mat& gray,
                                                     plugins::common::GrayEntropy& entropy,
                                                     double threshold_bits,
                                                     const cv::Rect& central);

  // Low cells in the whole grid at the last find() (diagnostic).
  [[nodiscard]] int low_cell_count() const noexcept { return low_cells_; }

 private:
  [[nodiscard]] cv::Rect cell_rect(const cv::Size& image, int column, int row) const;
  [[nodiscard]] static bool is_central(const cv::Rect& cell, const cv::Rect& central);

  int columns_;
  int rows_;
  double surface_step_;
  cv::Mat cell_means_;    // rows_ x columns_, CV_32F
  cv::Mat central_mask_;  // rows_ x columns_, 1 = central cell
  // (rows_ + 2) x (columns_ + 2), as cv::floodFill wants: 1 = not a low cell
  // (a barrier), 0 = unvisited low cell, >= 2 = the surface it was filled into.
  cv::Mat surface_labels_;
  int low_cells_ = 0;
};

}  // namespace monocle::agents::appearance_variation

#endif
