#include "monocle/hardware/live_value.hpp"

#include <spdlog/spdlog.h>

namespace monocle {
namespace {

// However often an input flaps, the log gives at most one line per this.
constexpr std::chrono::seconds kReportInterval{2};

double seconds(SteadyClock::duration d) {
  return std::chrono::duration<double>(d).count();
}

}  // namespace

InputFreshness::InputFreshness(std::string name, std::string what, SteadyClock::duration timeout)
    : name_(std::move(name)), what_(std::move(what)), timeout_(timeout), gate_(kReportInterval) {}

std::optional<double> InputFreshness::age_s(std::optional<SteadyClock::time_point> received_at,
                                            SteadyClock::time_point now) {
  if (!started_.has_value()) started_ = now;
  std::optional<double> age;
  // A value stamped after `now` (read between the feed and the clock) is new.
  if (received_at.has_value() && now - *received_at <= timeout_) {
    age = std::max(0.0, seconds(now - *received_at));
  }
  // Before the first value the input has the timeout to start sending.
  const bool waiting = !received_at.has_value() && now - *started_ <= timeout_;
  if (!waiting) {
    report(age.has_value(), received_at.has_value(),
           received_at.has_value() ? seconds(now - *received_at) : 0.0, now);
  }
  return age;
}

void InputFreshness::report(bool known, bool ever_received, double age_s,
                            SteadyClock::time_point now) {
  if (known == reported_known_ || !gate_.allow(now)) return;
  reported_known_ = known;
  ++warnings_;
  if (known) {
    spdlog::warn("{}: receiving again; {} is known again", name_, what_);
  } else if (!ever_received) {
    spdlog::warn("{}: nothing received in {:.2f} s; {} is unknown until a sample arrives", name_,
                 seconds(timeout_), what_);
  } else {
    spdlog::warn(
        "{}: silent, the last sample is {:.2f} s old (timeout {:.2f} s, --input-timeout); {} is "
        "unknown until it sends again",
        name_, age_s, seconds(timeout_), what_);
  }
}

}  // namespace monocle
