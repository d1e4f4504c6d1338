// What every benchmark reports: the median of its interleaved repetitions
// (the machines are shared and noisy; the median ignores the odd slow run).
#ifndef MONOCLE_BENCH_BENCH_STATS_HPP
#define MONOCLE_BENCH_BENCH_STATS_HPP

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

namespace monocle::bench {

// The upper median of `values`; 0 for none.
inline double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

// Microseconds per item of one call of `work`, which handles `items` items.
template <typename Work>
double microseconds_per(std::size_t items, Work&& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
             .count() /
         static_cast<double>(items);
}

}  // namespace monocle::bench

#endif
