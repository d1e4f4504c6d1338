#include "monocle/base/mqtt_url.hpp"

#include "monocle/base/port_number.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace monocle {

std::string MqttUrl::server_uri() const {
  return fmt::format("tcp://{}:{}", host, port);
}

std::string MqttUrl::text() const {
  return fmt::format("mqtt://{}:{}/{}", host, port, topic);
}

MqttUrl parse_mqtt_url(std::string_view text) {
  constexpr std::string_view kScheme = "mqtt://";
  if (!text.starts_with(kScheme)) throw std::invalid_argument("it does not start with mqtt://");
  std::string_view rest = text.substr(kScheme.size());
  const size_t slash = rest.find('/');
  if (slash == std::string_view::npos)
    throw std::invalid_argument("it has no topic after the host");
  const std::string_view authority = rest.substr(0, slash);
  const std::string_view topic = rest.substr(slash + 1);

  MqttUrl url;
  std::string_view port_text;
  if (authority.starts_with('[')) {  // [IPv6]:port
    const size_t close = authority.find(']');
    if (close == std::string_view::npos) throw std::invalid_argument("an IPv6 host lacks its ']'");
    url.host = std::string(authority.substr(0, close + 1));
    const std::string_view after = authority.substr(close + 1);
    if (!after.empty()) {
      if (!after.starts_with(':')) throw std::invalid_argument("a ':' must follow the IPv6 host");
      port_text = after.substr(1);
      if (port_text.empty()) throw std::invalid_argument("the port after ':' is empty");
    }
  } else {
    const size_t colon = authority.find(':');
    url.host = std::string(authority.substr(0, colon));
    if (colon != std::string_view::npos) {
      port_text = authority.substr(colon + 1);
      if (port_text.empty()) throw std::invalid_argument("the port after ':' is empty");
    }
  }
  if (url.host.empty() || url.host == "[]") throw std::invalid_argument("it names no host");
  if (!port_text.empty()) {
    const std::optional<uint16_t> port = parse_port_number(port_text);
    if (!port.has_value()) {
      throw std::invalid_argument(
          fmt::format("port '{}' is not a number within 1..65535", port_text));
    }
    url.port = *port;
  }
  if (topic.empty()) throw std::invalid_argument("it has no topic after the host");
  if (topic.find_first_of("+#") != std::string_view::npos) {
    throw std::invalid_argument(
        fmt::format("topic '{}' holds an MQTT wildcard ('+' or '#')", topic));
  }
  if (topic.ends_with('/') || topic.find("//") != std::string_view::npos) {
    throw std::invalid_argument(fmt::format("topic '{}' has an empty level", topic));
  }
  url.topic = std::string(topic);
  return url;
}

}  // namespace monocle
