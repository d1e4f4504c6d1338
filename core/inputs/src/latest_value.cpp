#include "monocle/inputs/latest_value.hpp"

#include "monocle/base/printable_text.hpp"

#include <spdlog/spdlog.h>

namespace monocle {
namespace {

constexpr std::chrono::seconds kWarningInterval{5};
constexpr size_t kShownPayload = 80;  // characters of a refused payload in the warning

std::variant<Sample<Orientation>, std::string> parse(std::string_view payload, Orientation*) {
  return parse_orientation_payload(payload);
}
std::variant<Sample<double>, std::string> parse(std::string_view payload, double*) {
  return parse_speed_payload(payload);
}

}  // namespace

template <class T>
LatestValue<T>::LatestValue(std::string name) : name_(std::move(name)), gate_(kWarningInterval) {}

template <class T>
void LatestValue<T>::offer(std::string_view payload, SteadyClock::time_point received_at) noexcept {
  try {
    auto parsed = parse(payload, static_cast<T*>(nullptr));
    if (const Sample<T>* sample = std::get_if<Sample<T>>(&parsed)) {
      {
        const std::lock_guard lock(mutex_);
        latest_ = Timed<T>{sample->value, received_at, sample->t};
      }
      ++received_;
      return;
    }
    ++malformed_;
    if (!gate_.allow(received_at)) return;
    const std::string shown(payload.substr(0, kShownPayload));
    spdlog::warn("{}: dropped a malformed sample ({}): '{}'{}{}", name_,
                 std::get<std::string>(parsed), printable_text(shown),
                 payload.size() > kShownPayload ? "..." : "",
                 gate_.held_back() > 0
                     ? fmt::format("; {} more dropped since the last warning", gate_.held_back())
                     : std::string());
  } catch (...) {  // out of memory while logging: the sample is lost, the run goes on
  }
}

template <class T>
std::optional<Timed<T>> LatestValue<T>::latest() const {
  const std::lock_guard lock(mutex_);
  return latest_;
}

template class LatestValue<Orientation>;
template class LatestValue<double>;

}  // namespace monocle
