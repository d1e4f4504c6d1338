// Keeps a warning that can repeat from flooding the log: the first one
// passes, then at most one per interval; what was held back is counted so
// that the next one can say how many were not shown.
#ifndef MONOCLE_BASE_WARNING_GATE_HPP
#define MONOCLE_BASE_WARNING_GATE_HPP

#include <chrono>
#include <cstdint>
#include <optional>

namespace monocle {

class WarningGate {
 public:
  using Clock = std::chrono::steady_clock;
  explicit WarningGate(Clock::duration interval) : interval_(interval) {}

  // True when a warning may be logged at `now`; then held_back() is what
  // was refused since the last one (and starts again from 0 afterwards).
  bool allow(Clock::time_point now) {
    if (last_.has_value() && now - *last_ < interval_) {
      ++refused_;
      return false;
    }
    last_ = now;
    held_back_ = refused_;
    refused_ = 0;
    return true;
  }
  [[nodiscard]] uint64_t held_back() const noexcept { return held_back_; }

 private:
  Clock::duration interval_;
  std::optional<Clock::time_point> last_;
  uint64_t refused_ = 0;
  uint64_t held_back_ = 0;
};

}  // namespace monocle

#endif
