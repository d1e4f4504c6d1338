// How monocle's MQTT clients (--publish, a live --imu / --odometry) retry a
// broker that does not answer: the first retry after 0.25 s, each next one
// twice as late up to 2 s, and back to 0.25 s once connected
// (docs/mqtt.md, docs/sources.md). One policy for both, so they cannot drift.
#ifndef MONOCLE_BASE_RECONNECT_BACKOFF_HPP
#define MONOCLE_BASE_RECONNECT_BACKOFF_HPP

#include <algorithm>
#include <chrono>

namespace monocle {

class ReconnectBackoff {
 public:
  static constexpr std::chrono::milliseconds kFirst{250};
  static constexpr std::chrono::milliseconds kLongest{2000};

  // How long to wait before the next attempt.
  [[nodiscard]] std::chrono::milliseconds delay() const noexcept { return delay_; }
  // An attempt failed: the next wait is twice as long, at most kLongest.
  void failed() noexcept { delay_ = std::min(delay_ * 2, kLongest); }
  // Connected: a later loss starts again from kFirst.
  void reset() noexcept { delay_ = kFirst; }

 private:
  std::chrono::milliseconds delay_ = kFirst;
};

}  // namespace monocle

#endif
