#include "floor_exemplar_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace monocle::agents::floor_detection {

namespace {

// MAD of a normal distribution times this is its standard deviation.
constexpr double kMadToSigma = 1.4826;

float median_of(std::vector<float>& values) {
  if (values.empty()) return 0.0F;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

float nearest_distance(const float* descriptor, const cv::Mat& exemplars, int skip_row) {
  float best = std::numeric_limits<float>::max();
  for (int row = 0; row < exemplars.rows; ++row) {
    if (row == skip_row) continue;
    best =
        std::min(best, chi_square_distance(descriptor, exemplars.ptr<float>(row), exemplars.cols));
  }
  return best;
}

}  // namespace

FloorExemplarModel::FloorExemplarModel(const ExemplarModelSettings& settings)
    : settings_(settings) {}

void FloorExemplarModel::update(const CellDescriptors& cells, const cv::Mat& reference) {
  const cv::Mat& descriptors = cells.rows();
  // Exemplars of this frame, and where each came from (to leave it out of
  // its own comparison: every cell resembles itself).
  const int reference_count = cv::countNonZero(reference);
  current_.create(reference_count, descriptors.cols, CV_32F);
  current_index_.create(reference_count, 1, CV_32S);
  std::vector<int> own_row(static_cast<size_t>(descriptors.rows), -1);
  int next = 0;
  for (int index = 0; index < descriptors.rows; ++index) {
    if (reference.at<uint8_t>(index / reference.cols, index % reference.cols) == 0) continue;
    descriptors.row(index).copyTo(current_.row(next));
    current_index_.at<int>(next) = index;
    own_row[static_cast<size_t>(index)] = next;
    ++next;
  }

  novelty_.create(cells.grid(), CV_32F);
  for (int index = 0; index < descriptors.rows; ++index) {
    const auto* descriptor = descriptors.ptr<float>(index);
    float best = nearest_distance(descriptor, current_, own_row[static_cast<size_t>(index)]);
    for (const cv::Mat& kept : history_)
      best = std::min(best, nearest_distance(descriptor, kept, -1));
    // A lone reference cell with no history has nothing to compare with.
    if (best == std::numeric_limits<float>::max()) best = 0.0F;
    novelty_.at<float>(index / novelty_.cols, index % novelty_.cols) = best;
  }

  // Robust scale from the reference cells' own novelty: median and MAD
  // ignore the few that hold something else than floor.
  reference_novelty_.clear();
  for (int row = 0; row < current_.rows; ++row) {
    const int index = current_index_.at<int>(row);
    reference_novelty_.push_back(novelty_.at<float>(index / novelty_.cols, index % novelty_.cols));
  }
  sorted_.assign(reference_novelty_.begin(), reference_novelty_.end());
  median_ = median_of(sorted_);
  deviations_.clear();
  for (const float value : reference_novelty_) {
    deviations_.push_back(std::fabs(value - static_cast<float>(median_)));
  }
  spread_ = std::max(settings_.min_spread, kMadToSigma * median_of(deviations_));
  novelty_.convertTo(novelty_z_, CV_32F, 1.0 / spread_, -median_ / spread_);

  // Keep this frame's reference for later frames, minus its outliers: an
  // obstacle reaching the strip must not become "floor" for the frames after.
  if (settings_.memory_frames <= 0) return;
  cv::Mat kept(0, descriptors.cols, CV_32F);
  for (int row = 0; row < current_.rows; ++row) {
    const double z = (reference_novelty_[static_cast<size_t>(row)] - median_) / spread_;
    if (z <= settings_.outlier_z) kept.push_back(current_.row(row));
  }
  history_.push_back(std::move(kept));
  while (static_cast<int>(history_.size()) > settings_.memory_frames) history_.pop_front();
}

}  // namespace monocle::agents::floor_detection
