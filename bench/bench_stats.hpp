// What every benchmark reports: the median of its interleaved repetitions
// (the machines are shared and noisy; the median ignores the odd slow run).
#ifndef MONOCLE_BENCH_BENCH_STATS_HPP
#define MONOCLE_BENCH_BENCH_STATS_HPP

#include <algorithm>
#include <vector>

namespace monocle::bench {

// The upper median of `values`; 0 for none.
inline double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

}  // namespace monocle::bench

#endif
