// How wrong the model is on samples it has not learnt yet: every n-th
// teacher sample is predicted before it is learnt, and its relative error
// |predicted - taught| / taught joins a bounded window. The confidence the
// agent reports is a falling line of the window's median, so it says how
// often the agent has been right on unseen data, not how much it has seen.
// Each check also keeps how far the sample was from its nearest exemplar:
// the typical distance of a look the model knows, against which a look it
// has never seen (much farther from every exemplar) is told apart.
#ifndef MONOCLE_APPEARANCE_DISTANCE_HELD_OUT_ERROR_HPP
#define MONOCLE_APPEARANCE_DISTANCE_HELD_OUT_ERROR_HPP

#include <cstddef>
#include <deque>
#include <optional>
#include <vector>

namespace monocle::agents::appearance_distance {

// Fewer held-out checks than this are no basis for a confidence.
inline constexpr size_t kLeastChecks = 3;

class HeldOutError {
 public:
  explicit HeldOutError(size_t window) : window_(window) {}

  // `nearest`: the sample's standardised distance to its nearest exemplar.
  void add(double predicted_m, double taught_m, double nearest);
  // The median relative error over the window, nullopt below kLeastChecks.
  [[nodiscard]] std::optional<double> median() const;
  // The median nearest-exemplar distance of the checks, nullopt below kLeastChecks.
  [[nodiscard]] std::optional<double> median_nearest() const;
  [[nodiscard]] size_t count() const noexcept { return errors_.size(); }
  [[nodiscard]] std::vector<double> errors() const { return {errors_.begin(), errors_.end()}; }
  [[nodiscard]] std::vector<double> nearest() const { return {nearest_.begin(), nearest_.end()}; }
  // Replaces the window by saved checks (the newest last, both of one
  // length); extra old ones drop.
  void restore(const std::vector<double>& errors, const std::vector<double>& nearest);

 private:
  size_t window_;
  std::deque<double> errors_;
  std::deque<double> nearest_;
};

// How familiar a look is: 1 when its nearest exemplar is no farther than
// the held-out checks' median, falling as typical / nearest beyond it.
[[nodiscard]] double familiarity(double nearest, double typical_nearest);

// most_sure at no error, falling linearly to 0 at `zero_at`.
[[nodiscard]] double confidence_of_error(double median_relative_error, double most_sure,
                                         double zero_at);

}  // namespace monocle::agents::appearance_distance

#endif
