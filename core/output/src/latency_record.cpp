#include "monocle/output/latency_record.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace monocle {
namespace {

// The nearest-rank percentile of `values` (sorted here, a copy).
double percentile(std::vector<float> values, double fraction) {
  const auto rank = static_cast<size_t>(std::ceil(fraction * static_cast<double>(values.size())));
  const size_t index = std::clamp<size_t>(rank, 1, values.size()) - 1;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index),
                   values.end());
  return values[index];
}

}  // namespace

void LatencyRecord::add(std::chrono::steady_clock::duration latency) {
  ms_.push_back(std::chrono::duration<float, std::milli>(latency).count());
}

void LatencyRecord::add_ms(double ms) {
  ms_.push_back(static_cast<float>(ms));
}

std::optional<LatencySummary> LatencyRecord::summary() const {
  if (ms_.empty()) return std::nullopt;
  LatencySummary summary;
  summary.decisions = ms_.size();
  summary.p50_ms = percentile(ms_, 0.50);
  summary.p95_ms = percentile(ms_, 0.95);
  summary.p99_ms = percentile(ms_, 0.99);
  summary.max_ms = *std::max_element(ms_.begin(), ms_.end());
  // A tenth of the decisions at each end (at least one): a latency that
  // grows through the run (frames queueing) shows as late well above early.
  const auto tenth = static_cast<std::ptrdiff_t>(std::max<size_t>(1, ms_.size() / 10));
  summary.early_p50_ms = percentile({ms_.begin(), ms_.begin() + tenth}, 0.50);
  summary.late_p50_ms = percentile({ms_.end() - tenth, ms_.end()}, 0.50);
  summary.steady_p99_ms =
      ms_.size() > 1 ? percentile({ms_.begin() + 1, ms_.end()}, 0.99) : summary.p99_ms;
  return summary;
}

}  // namespace monocle
