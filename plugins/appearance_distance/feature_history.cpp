#include "feature_history.hpp"

namespace monocle::agents::appearance_distance {

void FeatureHistory::keep(uint64_t sequence, Features features) {
  for (auto& [kept, values] : frames_) {
    if (kept == sequence) {
      values = std::move(features);
      return;
    }
  }
  if (capacity_ == 0) return;
  if (frames_.size() >= capacity_) frames_.pop_front();
  frames_.emplace_back(sequence, std::move(features));
}

const Features* FeatureHistory::find(uint64_t sequence) const noexcept {
  for (const auto& [kept, values] : frames_) {
    if (kept == sequence) return &values;
  }
  return nullptr;
}

}  // namespace monocle::agents::appearance_distance
