// The floor's appearance as a set of exemplars: the descriptors of the
// reference cells (the floor just ahead of the robot) of this frame and of a
// few earlier ones. A cell is floor-like when some exemplar resembles it; its
// novelty is the distance to the nearest exemplar. Exemplars rather than one
// mean model because real floors (posters, rugs, tiles with grout) mix
// several appearances, and a mean of them resembles none.
//
// Novelty is judged relative to the reference itself: the current reference
// cells' own (leave-one-out, this frame only) novelties give the median and
// MAD that scale every cell's novelty into a robust z-score, so "how
// different is different" follows how varied this floor is. This frame only:
// against kept copies of itself the reference would look perfectly explained
// and the scale would collapse. While the strip holds more outliers than
// floor, the scale of the last mostly-floor strip stays in use.
//
// The memory also guards the reference: a reference cell unlike every kept
// exemplar is not floor (an obstacle reaching the strip just ahead of the
// robot); it is left out of the exemplars and keeps its high z-score.
#ifndef MONOCLE_FLOOR_DETECTION_FLOOR_EXEMPLAR_MODEL_HPP
#define MONOCLE_FLOOR_DETECTION_FLOOR_EXEMPLAR_MODEL_HPP

#include "cell_descriptors.hpp"

#include <opencv2/core.hpp>

#include <cstddef>
#include <vector>

namespace monocle::agents::floor_detection {

struct ExemplarModelSettings {
  int memory_frames;  // earlier frames whose reference cells stay exemplars
  double min_spread;  // chi-square units: least novelty scale (uniform floors)
  double outlier_z;   // reference cells above this are not floor
};

class FloorExemplarModel {
 public:
  explicit FloorExemplarModel(const ExemplarModelSettings& settings);

  // Scores every cell of `cells` against the exemplars of `reference`
  // (CV_8UC1 over the cell grid, non-zero = reference cell) and the kept
  // ones. Afterwards novelty_z() holds one CV_32F robust z-score per cell.
  void update(const CellDescriptors& cells, const cv::Mat& reference);
  // Keeps this frame's reference cells that are clearly floor for later
  // frames: not outliers, at most half the outlier z from the memory, and
  // not where `exclude` (CV_8UC1 over the grid) is set — the agent excludes
  // the neighbours of non-floor cells, whose pooled descriptors hold part
  // of the obstacle: learnt, they would let it creep into the floor model
  // frame after frame as it approaches.
  // `view_explained`: most cells outside the strip look like the floor
  // model; then a strip mostly unlike the memory holds an obstacle, and the
  // memory is kept unchanged instead of running empty.
  void remember(const cv::Mat& exclude, bool view_explained);
  // More than a quarter of this frame's strip is unlike the memory.
  [[nodiscard]] bool strip_mostly_unlike() const noexcept;

  [[nodiscard]] const cv::Mat& novelty_z() const noexcept { return novelty_z_; }
  // Median and robust spread of the reference cells' novelty: how well the
  // exemplars explain the floor they were taken from.
  [[nodiscard]] double reference_median() const noexcept { return median_; }
  [[nodiscard]] double reference_spread() const noexcept { return spread_; }
  // Whether this frame's reference was checked against kept exemplars (there
  // were some): only then can a reference cell be judged not floor.
  [[nodiscard]] bool reference_checked() const noexcept { return reference_checked_; }
  // Reference cells of this frame unlike every kept exemplar.
  [[nodiscard]] int reference_outliers() const noexcept { return reference_outliers_; }

  void reset() noexcept { history_.clear(); }

 private:
  // Leave-one-out novelty of this frame's reference cells among themselves,
  // and the median and spread that scale every z-score.
  void scale_from_reference();
  // Marks the reference cells unlike every kept exemplar (clean_ = 0).
  void check_reference_against_memory();

  ExemplarModelSettings settings_;
  // One earlier frame's kept exemplars: the first rows of a buffer that is
  // reused when the frame's slot comes round again (no allocation once warm).
  struct KeptFrame {
    cv::Mat buffer;
    cv::Mat rows;  // buffer.rowRange(0, kept)
  };
  // At most memory_frames, the oldest overwritten first; the order does not
  // matter, only the nearest exemplar over all of them is used.
  std::vector<KeptFrame> history_;
  std::size_t oldest_ = 0;
  std::vector<int> own_row_;           // update()'s cell -> its row of current_, or -1
  cv::Mat current_;                    // this frame's reference descriptors
  cv::Mat current_index_;              // their cell indices (CV_32S)
  std::vector<uint8_t> clean_;         // per reference row, 1 = floor-like
  std::vector<uint8_t> vouches_;       // per reference row, 1 = an exemplar this frame
  std::vector<float> memory_novelty_;  // per reference row, to the kept exemplars
  cv::Mat novelty_;                    // per cell, distance to the nearest exemplar
  cv::Mat novelty_z_;
  std::vector<float> reference_novelty_;
  std::vector<float> sorted_;
  std::vector<float> deviations_;
  double median_ = 0.0;
  double spread_ = 0.0;
  // The scale of the last reference that was mostly floor: a strip filled
  // by an obstacle would scale novelty by the obstacle's own variety.
  double floor_median_ = 0.0;
  double floor_spread_ = 0.0;
  bool reference_checked_ = false;
  int reference_outliers_ = 0;
};

}  // namespace monocle::agents::floor_detection

#endif
