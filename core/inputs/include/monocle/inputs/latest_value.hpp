// The latest sample of a live input, written by its receiver's thread and
// read by the frame source once per frame. Malformed payloads are dropped,
// counted and warned about (at most one line per few seconds, naming the
// input); the sender's samples are taken in the order they arrive.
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
  // dropped and counted when malformed. Never throws.
  void offer(std::string_view payload, SteadyClock::time_point received_at) noexcept;

  [[nodiscard]] std::optional<Timed<T>> latest() const override;
  [[nodiscard]] std::string describe() const override { return name_; }
  [[nodiscard]] uint64_t received() const noexcept { return received_.load(); }    // taken
  [[nodiscard]] uint64_t malformed() const noexcept { return malformed_.load(); }  // dropped

 private:
  std::string name_;
  mutable std::mutex mutex_;
  std::optional<Timed<T>> latest_;  // guarded by mutex_
  WarningGate gate_;                // on the receiver's thread only
  std::atomic<uint64_t> received_{0};
  std::atomic<uint64_t> malformed_{0};
};

extern template class LatestValue<Orientation>;
extern template class LatestValue<double>;

}  // namespace monocle

#endif
