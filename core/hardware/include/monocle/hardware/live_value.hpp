// Live inputs as the frame source sees them: a feed that something else keeps
// up to date on threads of its own (inputs/: an MQTT topic, a UDP port), read
// once per frame for its latest value. Declared here so that the hardware
// agent needs neither the MQTT client nor Asio.
#ifndef MONOCLE_HARDWARE_LIVE_VALUE_HPP
#define MONOCLE_HARDWARE_LIVE_VALUE_HPP

#include "monocle/base/input_age.hpp"
#include "monocle/base/warning_gate.hpp"

#include <chrono>
#include <memory>
#include <optional>
#include <string>

namespace monocle {

using SteadyClock = std::chrono::steady_clock;

// A value as received: when it arrived by our clock, which its age is
// measured from, and the sender's own time, kept for information only (the
// sender's clock is not ours).
template <class T>
struct Timed {
  T value{};
  SteadyClock::time_point received_at;
  double sender_t = 0.0;
};

template <class T>
class LiveFeed {
 public:
  LiveFeed() = default;
  LiveFeed(const LiveFeed&) = delete;
  LiveFeed& operator=(const LiveFeed&) = delete;
  LiveFeed(LiveFeed&&) = delete;
  LiveFeed& operator=(LiveFeed&&) = delete;
  virtual ~LiveFeed() = default;

  // The last value received, none before the first. Safe from any thread.
  [[nodiscard]] virtual std::optional<Timed<T>> latest() const = 0;
  // The flag and address, for logs: "--imu mqtt://127.0.0.1:1883/robot/imu".
  [[nodiscard]] virtual std::string describe() const = 0;
};

// Decides, frame by frame, whether a live input's latest value is fresh
// enough to use, and says so in the log when that changes: once when the
// input goes silent (or never starts), once when it comes back, at most one
// such line per 2 s however often it flaps (the state the log last
// gave then catches up). Never a line per frame.
class InputFreshness {
 public:
  // `name` as describe() gives it; `what` is what goes unknown ("the camera
  // orientation"); values older than `timeout` are unknown.
  InputFreshness(std::string name, std::string what, SteadyClock::duration timeout);

  // The age of a value received at `received_at` (none: nothing yet) for a
  // frame taken at `now`, or none when it is older than the timeout.
  std::optional<double> age_s(std::optional<SteadyClock::time_point> received_at,
                              SteadyClock::time_point now);
  // Lines logged about silence and return, for tests.
  [[nodiscard]] uint64_t warnings() const noexcept { return warnings_; }

 private:
  void report(bool known, bool ever_received, double age_s, SteadyClock::time_point now);

  std::string name_;
  std::string what_;
  SteadyClock::duration timeout_;
  std::optional<SteadyClock::time_point> started_;
  bool reported_known_ = true;  // what the log last said; nothing said yet = fine
  WarningGate gate_;
  uint64_t warnings_ = 0;
};

// A feed and its freshness: the value for one frame, with its age recorded
// in `age` (live, and none when unknown).
template <class T>
class LiveInput {
 public:
  LiveInput(std::shared_ptr<const LiveFeed<T>> feed, std::string what,
            SteadyClock::duration timeout)
      : feed_(std::move(feed)), freshness_(feed_->describe(), std::move(what), timeout) {}

  std::optional<T> read(SteadyClock::time_point now, InputAge& age) {
    const std::optional<Timed<T>> latest = feed_->latest();
    age.live = true;
    age.age_s = freshness_.age_s(
        latest.has_value() ? std::optional(latest->received_at) : std::nullopt, now);
    if (!age.age_s.has_value()) return std::nullopt;
    return latest->value;
  }

 private:
  std::shared_ptr<const LiveFeed<T>> feed_;
  InputFreshness freshness_;
};

}  // namespace monocle

#endif
