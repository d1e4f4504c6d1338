// The features of the last few frames, by frame sequence: a teacher's label
// for frame N arrives on the message space before frame N+1's calls, and
// must train on frame N's appearance, not on the frame the agent is at.
#ifndef MONOCLE_APPEARANCE_DISTANCE_FEATURE_HISTORY_HPP
#define MONOCLE_APPEARANCE_DISTANCE_FEATURE_HISTORY_HPP

#include "appearance_features.hpp"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <utility>

namespace monocle::agents::appearance_distance {

class FeatureHistory {
 public:
  explicit FeatureHistory(size_t frames) : capacity_(frames) {}

  // Keeps `features` for `sequence`, dropping the oldest frame when full.
  // A sequence already kept is replaced.
  void keep(uint64_t sequence, Features features);
  // The features of frame `sequence`, or nullptr when it was not kept (or
  // has been dropped since).
  [[nodiscard]] const Features* find(uint64_t sequence) const noexcept;

 private:
  size_t capacity_;
  std::deque<std::pair<uint64_t, Features>> frames_;
};

}  // namespace monocle::agents::appearance_distance

#endif
