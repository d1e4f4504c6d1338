// The learnt regression from appearance to distance: k nearest neighbours
// over a bounded memory of (features, log distance) exemplars, each feature
// dimension standardised by the running mean and variance of every sample
// learnt.
//
// Why k-NN: it learns from the first sample on, has nothing to tune but k,
// cannot diverge, and its memory is a list of numbers that is easy to save,
// check and load. Why log distance: the teachers' errors are relative (a
// metre off at 6 m matters as little as 10 cm at 0.6 m), and averaging logs
// is averaging ratios. Bounded: once full, a new sample replaces the
// exemplar nearest to it, so the memory keeps covering every look it has
// seen (and adapts the labels where it has seen a look again) instead of
// forgetting the oldest scenes.
#ifndef MONOCLE_APPEARANCE_DISTANCE_EXEMPLAR_MODEL_HPP
#define MONOCLE_APPEARANCE_DISTANCE_EXEMPLAR_MODEL_HPP

#include "appearance_features.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace monocle::agents::appearance_distance {

struct Exemplar {
  Features features;
  float log_distance = 0.0F;  // natural log of metres
};

struct Prediction {
  double distance_m = 0.0;
  double nearest = 0.0;  // standardised distance to the nearest exemplar
};

// Everything the model is, as numbers: what learned_state.hpp saves.
struct ModelSnapshot {
  uint64_t samples = 0;      // learnt in all, including those that replaced others
  std::vector<double> mean;  // per dimension, over every sample learnt
  std::vector<double> m2;    // sum of squared deviations (Welford)
  std::vector<Exemplar> exemplars;
};

class ExemplarModel {
 public:
  ExemplarModel(int dimension, int neighbours, int capacity);

  // Learns that `features` were seen `distance_m` (> 0) from the obstacle.
  void learn(const Features& features, double distance_m);
  // The distance the neighbours of `features` suggest; nullopt with no exemplar.
  [[nodiscard]] std::optional<Prediction> predict(const Features& features) const;

  [[nodiscard]] size_t size() const noexcept { return snapshot_.exemplars.size(); }
  [[nodiscard]] uint64_t samples() const noexcept { return snapshot_.samples; }
  [[nodiscard]] int dimension() const noexcept { return dimension_; }
  [[nodiscard]] int capacity() const noexcept { return capacity_; }
  [[nodiscard]] const ModelSnapshot& snapshot() const noexcept { return snapshot_; }
  // Replaces the model by a loaded one, checked by the caller to have this
  // model's dimension; exemplars past the capacity are dropped.
  void restore(ModelSnapshot snapshot);

 private:
  // 1 / standard deviation per dimension (1 while a dimension has no spread).
  [[nodiscard]] std::vector<double> inverse_scales() const;
  [[nodiscard]] static double squared_distance(const Features& a, const Features& b,
                                               const std::vector<double>& inverse_scale);

  int dimension_;
  int neighbours_;
  int capacity_;
  ModelSnapshot snapshot_;
};

}  // namespace monocle::agents::appearance_distance

#endif
