// The median of a sample, in place: what the agents' robust estimates
// (Theil-Sen lines, median speeds, median and spread of rows) are built on.
// Pure arithmetic, any thread.
#ifndef MONOCLE_PLUGINS_COMMON_MEDIAN_HPP
#define MONOCLE_PLUGINS_COMMON_MEDIAN_HPP

#include <algorithm>
#include <cstddef>
#include <vector>

namespace monocle::plugins::common {

// The median of `values`, reordering them (nth_element, no allocation); the
// upper one of an even count. `values` must not be empty.
[[nodiscard]] inline double median_of(std::vector<double>& values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace monocle::plugins::common

#endif
