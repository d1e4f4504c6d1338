// Where --imu or --odometry is read live: an MQTT topic subscribed to,
// mqtt://HOST[:PORT]/TOPIC, or a UDP port listened on, udp://[HOST:]PORT.
// Any other text names a CSV file, as before.
#ifndef MONOCLE_INPUTS_LIVE_INPUT_ADDRESS_HPP
#define MONOCLE_INPUTS_LIVE_INPUT_ADDRESS_HPP

#include "monocle/base/mqtt_url.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

namespace monocle {

struct UdpAddress {
  std::string host = "127.0.0.1";  // loopback unless the address names a host
  uint16_t port = 0;
};

struct LiveInputAddress {
  std::variant<MqttUrl, UdpAddress> where;
  // The address again, for the logs and the summary.
  [[nodiscard]] std::string text() const;
};

// None when `text` is neither mqtt:// nor udp:// (a file). Throws
// std::invalid_argument saying what is wrong with an mqtt:// or udp://
// address (the caller adds the flag): no topic, a bad port, no port.
std::optional<LiveInputAddress> parse_live_input_address(std::string_view text);

// The longest timeout a live input may be given (--input-timeout, libmonocle's
// input_timeout_s); a timeout must be above 0 and at most this.
inline constexpr double kMaxInputTimeoutS = 3600.0;
// NaN fails both comparisons, so it is refused too.
[[nodiscard]] constexpr bool valid_input_timeout(double seconds) noexcept {
  return seconds > 0.0 && seconds <= kMaxInputTimeoutS;
}

}  // namespace monocle

#endif
