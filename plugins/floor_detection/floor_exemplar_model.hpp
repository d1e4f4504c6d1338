// The floor's appearance as a set of exemplars: the descriptors of the
// reference cells (the floor just ahead of the robot) of this frame and of a
// few earlier ones. A cell is floor-like when some exemplar resembles it; its
// novelty is the distance to the nearest exemplar. Exemplars rather than one
// mean model because real floors (posters, rugs, tiles with grout) mix
// several appearances, and a mean of them resembles none.
//
// Novelty is judged relative to the reference itself: the reference cells'
// own (leave-one-out) novelties give the median and MAD that scale every
// cell's novelty into a robust z-score, so "how different is different"
// follows how varied this floor is.
#ifndef MONOCLE_FLOOR_DETECTION_FLOOR_EXEMPLAR_MODEL_HPP
#define MONOCLE_FLOOR_DETECTION_FLOOR_EXEMPLAR_MODEL_HPP

#include "cell_descriptors.hpp"

#include <opencv2/core.hpp>

#include <deque>
#include <vector>

namespace monocle::agents::floor_detection {

struct ExemplarModelSettings {
  int memory_frames;  // earlier frames whose reference cells stay exemplars
  double min_spread;  // chi-square units: least novelty scale (uniform floors)
  double outlier_z;   // reference cells above this are not kept for later frames
};

class FloorExemplarModel {
 public:
  explicit FloorExemplarModel(const ExemplarModelSettings& settings);

  // Scores every cell of `cells` against the exemplars of `reference`
  // (CV_8UC1 over the cell grid, non-zero = reference cell) and the kept
  // ones, then keeps this frame's reference inliers for later frames.
  // Afterwards novelty_z() holds one CV_32F robust z-score per cell.
  void update(const CellDescriptors& cells, const cv::Mat& reference);

  [[nodiscard]] const cv::Mat& novelty_z() const noexcept { return novelty_z_; }
  // Median and robust spread of the reference cells' novelty: how well the
  // exemplars explain the floor they were taken from.
  [[nodiscard]] double reference_median() const noexcept { return median_; }
  [[nodiscard]] double reference_spread() const noexcept { return spread_; }

  void reset() noexcept { history_.clear(); }

 private:
  ExemplarModelSettings settings_;
  std::deque<cv::Mat> history_;  // kept exemplars, one matrix per earlier frame
  cv::Mat current_;              // this frame's reference descriptors
  cv::Mat current_index_;        // their cell indices (CV_32S)
  cv::Mat novelty_;              // per cell, distance to the nearest exemplar
  cv::Mat novelty_z_;
  std::vector<float> reference_novelty_;
  std::vector<float> sorted_;
  std::vector<float> deviations_;
  double median_ = 0.0;
  double spread_ = 0.0;
};

}  // namespace monocle::agents::floor_detection

#endif
