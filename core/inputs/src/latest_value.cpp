#include "monocle/inputs/latest_value.hpp"

#include "monocle/base/printable_text.hpp"

#include <spdlog/spdlog.h>

namespace monocle {
namespace {

constexpr std::chrono::seconds kWarningInterval{5};
constexpr size_t kShownPayload = 80;  // characters of a refused payload in the warning
// A sample sent up to this long before the latest one arrived after it: UDP
// delivers out of order, and taking it would put an older reading in place of
// a newer one. Further back than this is the sender's clock starting again
// (a restarted sender whose "t" counts from its own start), not a late packet.
constexpr double kReorderWindowS = 1.0;

// "; N more dropped since the last warning" when the gate held some back.
std::string held_back_note(const WarningGate& gate) {
  return gate.held_back() > 0
             ? fmt::format("; {} more dropped since the last warning", gate.held_back())
             : std::string();
}

std::variant<Sample<Orientation>, std::string> parse(std::string_view payload,
                                                     Orientation* /*tag*/) {
  return parse_orientation_payload(payload);
}
std::variant<Sample<double>, std::string> parse(std::string_view payload, double* /*tag*/) {
  return parse_speed_payload(payload);
}

}  // namespace

template <class T>
LatestValue<T>::LatestValue(std::string name)
    : name_(std::move(name)), gate_(kWarningInterval), late_gate_(kWarningInterval) {}

template <class T>
void LatestValue<T>::offer(std::string_view payload, SteadyClock::time_point received_at) noexcept {
  try {
    auto parsed = parse(payload, static_cast<T*>(nullptr));
    if (const Sample<T>* sample = std::get_if<Sample<T>>(&parsed)) {
      if (take(*sample, received_at)) {
        ++received_;
        return;
      }
      ++out_of_order_;
      if (!late_gate_.allow(received_at)) return;
      spdlog::warn("{}: dropped a sample sent before the one already taken (t {} after {}){}",
                   name_, sample->t, last_sender_t_.value_or(0.0), held_back_note(late_gate_));
      return;
    }
    ++malformed_;
    if (!gate_.allow(received_at)) return;
    const std::string shown(payload.substr(0, kShownPayload));
    spdlog::warn("{}: dropped a malformed sample ({}): '{}'{}{}", name_,
                 std::get<std::string>(parsed), printable_text(shown),
                 payload.size() > kShownPayload ? "..." : "", held_back_note(gate_));
  } catch (...) {  // out of memory while logging: the sample is lost, the run goes on
  }
}

template <class T>
bool LatestValue<T>::take(const Sample<T>& sample, SteadyClock::time_point received_at) {
  const bool earlier = last_sender_t_.has_value() && sample.t < *last_sender_t_;
  if (earlier && *last_sender_t_ - sample.t <= kReorderWindowS) return false;
  if (earlier) {
    spdlog::info(
        "{}: the sender's time went back {:.3f} s (t {} after {}): taken as the sender "
        "starting again",
        name_, *last_sender_t_ - sample.t, sample.t, *last_sender_t_);
  }
  last_sender_t_ = sample.t;
  const std::lock_guard lock(mutex_);
  latest_ = Timed<T>{sample.value, received_at, sample.t};
  return true;
}

template <class T>
std::optional<Timed<T>> LatestValue<T>::latest() const {
  const std::lock_guard lock(mutex_);
  return latest_;
}

template class LatestValue<Orientation>;
template class LatestValue<double>;

}  // namespace monocle
