#include "floor_exemplar_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace monocle::agents::floor_detection {

namespace {

// MAD of a normal distribution times this is its standard deviation.
constexpr double kMadToSigma = 1.4826;
constexpr float kNone = std::numeric_limits<float>::max();
// Share of the outlier z within which the memory clearly knows a strip cell:
// only such cells are exemplars for this frame and kept for later ones.
constexpr double kVouchShare = 0.5;

float median_of(std::vector<float>& values) {
  if (values.empty()) return 0.0F;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// Nearest exemplar among the rows of `exemplars` whose `usable` flag is set
// (all when `usable` is null), skipping `skip_row`.
float nearest_distance(const float* descriptor, const cv::Mat& exemplars, int skip_row,
                       const std::vector<uint8_t>* usable = nullptr) {
  float best = kNone;
  for (int row = 0; row < exemplars.rows; ++row) {
    if (row == skip_row) continue;
    if (usable != nullptr && (*usable)[static_cast<size_t>(row)] == 0) continue;
    best =
        std::min(best, chi_square_distance(descriptor, exemplars.ptr<float>(row), exemplars.cols));
  }
  return best;
}

}  // namespace

FloorExemplarModel::FloorExemplarModel(const ExemplarModelSettings& settings)
    : settings_(settings) {
  history_.reserve(static_cast<std::size_t>(std::max(settings.memory_frames, 0)));
}

void FloorExemplarModel::scale_from_reference() {
  reference_novelty_.clear();
  for (int row = 0; row < current_.rows; ++row) {
    const float own = nearest_distance(current_.ptr<float>(row), current_, row);
    // A lone reference cell has nothing to compare with.
    reference_novelty_.push_back(own == kNone ? 0.0F : own);
  }
  sorted_.assign(reference_novelty_.begin(), reference_novelty_.end());
  median_ = median_of(sorted_);
  deviations_.clear();
  for (const float value : reference_novelty_) {
    deviations_.push_back(std::fabs(value - static_cast<float>(median_)));
  }
  spread_ = std::max(settings_.min_spread, kMadToSigma * median_of(deviations_));
}

void FloorExemplarModel::check_reference_against_memory() {
  clean_.assign(static_cast<size_t>(current_.rows), 1);
  vouches_.assign(static_cast<size_t>(current_.rows), 1);
  memory_novelty_.assign(static_cast<size_t>(current_.rows), 0.0F);
  reference_outliers_ = 0;
  reference_checked_ = std::any_of(history_.begin(), history_.end(),
                                   [](const KeptFrame& kept) { return kept.rows.rows > 0; });
  if (!reference_checked_) {
    floor_median_ = median_;
    floor_spread_ = spread_;
    return;
  }
  for (int row = 0; row < current_.rows; ++row) {
    float best = kNone;
    for (const KeptFrame& kept : history_) {
      best = std::min(best, nearest_distance(current_.ptr<float>(row), kept.rows, -1));
    }
    memory_novelty_[static_cast<size_t>(row)] = best;
    const double memory_z = (best - floor_median_) / floor_spread_;
    if (memory_z > settings_.outlier_z) {
      clean_[static_cast<size_t>(row)] = 0;
      ++reference_outliers_;
    }
    // A cell part floor, part obstacle (the pooled cells at an obstacle's
    // edge as it enters the strip) stays under the threshold, and as an
    // exemplar it would vouch for cells a little more obstacle, those for
    // the next: a chain of mixtures that makes the whole obstacle floor.
    // Only cells the memory clearly knows vouch for others.
    if (memory_z > kVouchShare * settings_.outlier_z) vouches_[static_cast<size_t>(row)] = 0;
  }
  // Mostly floor: this strip's scale is the floor's; otherwise keep the
  // last floor's scale for every z-score of this frame.
  if (4 * reference_outliers_ <= current_.rows) {
    floor_median_ = median_;
    floor_spread_ = spread_;
  } else {
    median_ = floor_median_;
    spread_ = floor_spread_;
  }
}

void FloorExemplarModel::update(const CellDescriptors& cells, const cv::Mat& reference) {
  const cv::Mat& descriptors = cells.rows();
  // Exemplars of this frame, and where each came from (to leave it out of
  // its own comparison: every cell resembles itself).
  const int reference_count = cv::countNonZero(reference);
  current_.create(reference_count, descriptors.cols, CV_32F);
  current_index_.create(reference_count, 1, CV_32S);
  std::vector<int>& own_row = own_row_;
  own_row.assign(static_cast<size_t>(descriptors.rows), -1);
  int next = 0;
  for (int index = 0; index < descriptors.rows; ++index) {
    if (reference.at<uint8_t>(index / reference.cols, index % reference.cols) == 0) continue;
    descriptors.row(index).copyTo(current_.row(next));
    current_index_.at<int>(next) = index;
    own_row[static_cast<size_t>(index)] = next;
    ++next;
  }
  scale_from_reference();
  check_reference_against_memory();

  novelty_.create(cells.grid(), CV_32F);
  for (int index = 0; index < descriptors.rows; ++index) {
    const int own = own_row[static_cast<size_t>(index)];
    float best = kNone;
    if (own >= 0 && clean_[static_cast<size_t>(own)] == 0) {
      // Not floor by the memory: judged by the memory alone, or this
      // outlier's likes in the strip would vouch for it.
      best = memory_novelty_[static_cast<size_t>(own)];
    } else {
      best = nearest_distance(descriptors.ptr<float>(index), current_, own, &vouches_);
      // The memory where it is needed: for the strip (its guard), and for
      // the rest of the view only while part of the strip is not floor (the
      // floor that part would have shown comes from the memory). A whole
      // floor strip is the floor's look now; older exemplars, from another
      // viewpoint or light, would only let more of an obstacle match.
      if (own >= 0 || reference_outliers_ > 0) {
        for (const KeptFrame& kept : history_) {
          best = std::min(best, nearest_distance(descriptors.ptr<float>(index), kept.rows, -1));
        }
      }
    }
    if (best == kNone) best = 0.0F;
    novelty_.at<float>(index / novelty_.cols, index % novelty_.cols) = best;
  }
  novelty_.convertTo(novelty_z_, CV_32F, 1.0 / spread_, -median_ / spread_);
}

bool FloorExemplarModel::strip_mostly_unlike() const noexcept {
  return reference_checked_ && 4 * reference_outliers_ > current_.rows;
}

void FloorExemplarModel::remember(const cv::Mat& exclude, bool view_explained) {
  // An obstacle reaching the strip must not become "floor" for the frames
  // after. When the strip stays unlike the memory for memory_frames frames
  // while the rest of the view is unlike it too, the memory runs empty and
  // the strip is floor again (a new floor, or new light). While the memory
  // still explains the rest of the view, an obstacle covers the strip: the
  // memory is held as it is.
  if (settings_.memory_frames <= 0) return;
  if (strip_mostly_unlike() && view_explained) return;
  KeptFrame* slot = nullptr;
  if (static_cast<int>(history_.size()) < settings_.memory_frames) {
    slot = &history_.emplace_back();
  } else {
    slot = &history_[oldest_];
    oldest_ = (oldest_ + 1) % history_.size();
  }
  if (slot->buffer.rows < current_.rows || slot->buffer.cols != current_.cols) {
    slot->buffer.create(current_.rows, current_.cols, CV_32F);
  }
  int kept = 0;
  for (int row = 0; row < current_.rows; ++row) {
    const auto r = static_cast<size_t>(row);
    const int index = current_index_.at<int>(row);
    if (clean_[r] == 0 || exclude.at<uint8_t>(index / exclude.cols, index % exclude.cols) != 0) {
      continue;
    }
    const double own_z = (reference_novelty_[r] - median_) / spread_;
    const double memory_z = reference_checked_ ? (memory_novelty_[r] - median_) / spread_ : 0.0;
    if (own_z <= settings_.outlier_z && memory_z <= kVouchShare * settings_.outlier_z) {
      current_.row(row).copyTo(slot->buffer.row(kept));
      ++kept;
    }
  }
  slot->rows = slot->buffer.rowRange(0, kept);
}

}  // namespace monocle::agents::floor_detection
