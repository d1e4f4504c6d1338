// The features of the last few frames, by frame sequence: a teacher's label
// for frame N arrives on the message space before frame N+1's calls, and
// must train on frame N's appearance, not on the frame the agent is at.
#ifndef MONOCLE_APPEARANCE_DISTANCE_FEATURE_HISTORY_HPP
#define MONOCLE_APPEARANCE_DISTANCE_FEATURE_HISTORY_HPP

#include "appearance_features.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace monocle::agents::appearance_distance {

class FeatureHistory {
 public:
  // Room for `frames` frames, made once: keeping a frame reuses the buffer
  // of the one it drops (no allocation in the steady state).
  explicit FeatureHistory(size_t frames) : slots_(frames) {}

  // Keeps `features` for `sequence`, dropping the oldest frame when full; a
  // sequence already kept is replaced. The kept values are swapped in, and
  // `features` gets the dropped (or replaced) frame's buffer back to fill
  // next time.
  void keep(uint64_t sequence, Features& features) noexcept;
  // The features of frame `sequence`, or nullptr when it was not kept (or
  // has been dropped since).
  [[nodiscard]] const Features* find(uint64_t sequence) const noexcept;

 private:
  struct Slot {
    bool used = false;
    uint64_t sequence = 0;
    Features values;
  };
  std::vector<Slot> slots_;
  size_t oldest_ = 0;  // the slot the next new frame takes, round the ring
};

}  // namespace monocle::agents::appearance_distance

#endif
