// An MQTT address as the command line gives it: mqtt://HOST[:PORT]/TOPIC.
// For --publish the topic is the prefix every published topic starts with; for
// --imu and --odometry it is the topic subscribed to (inputs/live_input_address.hpp).
#ifndef MONOCLE_BASE_MQTT_URL_HPP
#define MONOCLE_BASE_MQTT_URL_HPP

#include <cstdint>
#include <string>
#include <string_view>

namespace monocle {

struct MqttUrl {
  std::string host;      // a name, an IPv4 address or a bracketed IPv6 one ("[::1]")
  uint16_t port = 1883;  // MQTT's registered port when the URL names none
  std::string topic;     // without a leading or trailing '/'; may hold inner '/'

  // What the MQTT client library connects to: "tcp://HOST:PORT".
  [[nodiscard]] std::string server_uri() const;
  // The URL again, as the summary and the logs name it.
  [[nodiscard]] std::string text() const;
};

// Throws std::invalid_argument saying what is wrong (the caller adds which
// option it came from): another scheme, no host, a port outside 1..65535,
// no topic, or a topic with the MQTT wildcards '+' or '#', an empty level
// ("a//b") or a trailing '/'.
MqttUrl parse_mqtt_url(std::string_view text);

}  // namespace monocle

#endif
