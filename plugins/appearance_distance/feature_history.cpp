#include "feature_history.hpp"

#include <utility>

namespace monocle::agents::appearance_distance {

void FeatureHistory::keep(uint64_t sequence, Features& features) noexcept {
  for (Slot& slot : slots_) {
    if (slot.used && slot.sequence == sequence) {
      std::swap(slot.values, features);
      return;
    }
  }
  if (slots_.empty()) return;
  // The ring fills in order, so the next slot is the free one or the oldest.
  Slot& slot = slots_[oldest_];
  oldest_ = (oldest_ + 1) % slots_.size();
  slot.used = true;
  slot.sequence = sequence;
  std::swap(slot.values, features);
}

const Features* FeatureHistory::find(uint64_t sequence) const noexcept {
  for (const Slot& slot : slots_) {
    if (slot.used && slot.sequence == sequence) return &slot.values;
  }
  return nullptr;
}

}  // namespace monocle::agents::appearance_distance
