// The latest sample of a live input, written by its receiver's thread and
// read by the frame source once per frame. Malformed payloads are dropped,
// counted and warned about (at most one line per few seconds, naming the
// input). Samples are taken in the order they arrive, except one whose
// sender time "t" is up to 1 s before the latest taken: a packet delivered
// late, dropped and counted as out of order. Further back is the sender
// starting again, and taken.
#ifndef MONOCLE_INPUTS_LATEST_VALUE_HPP
#define MONOCLE_INPUTS_LATEST_VALUE_HPP

#include "monocle/base/warning_gate.hpp"
#include "monocle/inputs/payload.hpp"

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <string_view>

namespace monocle {

template <class T>
class LatestValue final : public LiveFeed<T> {
 public:
  // `name` is what describe() and the warnings give ("--imu udp://127.0.0.1:9000").
  explicit LatestValue(std::string name);

  // Takes one payload received at `received_at`: the new latest value, or
  // dropped and counted when malformed or out of order. Never throws. On the
  // receiver's thread only (one thread offers).
  void offer(std::string_view payload, SteadyClock::time_point received_at) noexcept;

  [[nodiscard]] std::optional<Timed<T>> latest() const override;
  [[nodiscard]] std::string describe() const override { return name_; }
  [[nodiscard]] uint64_t received() const noexcept { return received_.load(); }    // taken
  [[nodiscard]] uint64_t malformed() const noexcept { return malformed_.load(); }  // dropped
  // Dropped as sent before the latest taken (see above).
  [[nodiscard]] uint64_t out_of_order() const noexcept { return out_of_order_.load(); }

 private:
  // Whether `sample` becomes the latest (false: out of order).
  bool take(const Sample<T>& sample, SteadyClock::time_point received_at);

  std::string name_;
  mutable std::mutex mutex_;
  std::optional<Timed<T>> latest_;       // guarded by mutex_
  std::optional<double> last_sender_t_;  // on the receiver's thread only, as the gates
  WarningGate gate_;                     // malformed payloads
  WarningGate late_gate_;                // out-of-order samples
  std::atomic<uint64_t> received_{0};
  std::atomic<uint64_t> malformed_{0};
  std::atomic<uint64_t> out_of_order_{0};
};

extern template class LatestValue<Orientation>;
extern template class LatestValue<double>;

}  // namespace monocle

#endif
