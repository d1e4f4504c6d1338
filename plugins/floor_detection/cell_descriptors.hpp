// Per-cell texture descriptors of an image: for every square cell, the
// distribution of its gray levels, the distribution of its gradient
// strengths and (optionally) the distribution of its hues, each a normalised
// histogram. Together they tell "flat black
// with saturated dots" from "printed ink in every shade", which neither the
// cell's mean nor its variance can.
#ifndef MONOCLE_FLOOR_DETECTION_CELL_DESCRIPTORS_HPP
#define MONOCLE_FLOOR_DETECTION_CELL_DESCRIPTORS_HPP

#include <opencv2/core.hpp>

namespace monocle::agents::floor_detection {

struct DescriptorSettings {
  int cell_size;         // working pixels
  int gray_bins;         // bins of the gray-level histogram
  int gradient_bins;     // octaves of the gradient-strength histogram
  double flat_gradient;  // gray levels per pixel below which a pixel is flat
  double shading_sigma;  // share of the width; 0 = no shading removal
  bool pooling;          // average each cell with its 3x3 neighbourhood
  int hue_bins;          // bins of the hue histogram (plus one for unsaturated); 0 = none
};

class CellDescriptors {
 public:
  explicit CellDescriptors(const DescriptorSettings& settings);

  // Describes every whole cell of `gray` (CV_8UC1) and, with hue bins, of
  // `hsv` (CV_8UC3, OpenCV's 8-bit HSV, the same size; empty for a gray
  // source: every pixel unsaturated). Afterwards rows() holds one CV_32F row
  // per cell, row-major over the cell grid.
  void compute(const cv::Mat& gray, const cv::Mat& hsv);

  [[nodiscard]] const cv::Mat& rows() const noexcept { return descriptors_; }
  [[nodiscard]] cv::Size grid() const noexcept { return grid_; }
  [[nodiscard]] int cell_size() const noexcept { return settings_.cell_size; }
  [[nodiscard]] int length() const noexcept {
    return settings_.gray_bins + settings_.gradient_bins +
           (settings_.hue_bins > 0 ? settings_.hue_bins + 1 : 0);
  }

 private:
  void pool_neighbours();
  // Colour: hue soft-binned (circularly) with the pixel's saturation as
  // weight, the rest in the last, unsaturated bin. Gray normalisation
  // cannot tell a red brick wall from a gray floor; hue can.
  void add_hue(const cv::Mat& hsv, int rows, int cols);

  DescriptorSettings settings_;
  cv::Size grid_;
  // Reused buffers: nothing is allocated per frame once the size is stable.
  cv::Mat dx_, dy_, magnitude_, coarse_, shading_, normalised_;
  cv::Mat descriptors_, pooled_;
};

// Symmetric chi-square distance of two descriptors, each made of histograms
// that sum to one (0 = identical, 2 per histogram = disjoint); the same
// measure as cv::compareHist(HISTCMP_CHISQR_ALT) / 2, without its per-call
// overhead in the all-pairs loop.
[[nodiscard]] float chi_square_distance(const float* a, const float* b, int length) noexcept;

}  // namespace monocle::agents::floor_detection

#endif
