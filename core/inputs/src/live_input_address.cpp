#include "monocle/inputs/live_input_address.hpp"

#include "monocle/base/port_number.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace monocle {
namespace {

UdpAddress parse_udp(std::string_view rest) {
  UdpAddress address;
  std::string_view port_text = rest;
  if (rest.starts_with('[')) {  // [IPv6]:PORT
    const size_t close = rest.find("]:");
    if (close == std::string_view::npos) {
      throw std::invalid_argument("an IPv6 host needs ']:PORT' after it");
    }
    address.host = std::string(rest.substr(1, close - 1));
    port_text = rest.substr(close + 2);
  } else if (const size_t colon = rest.rfind(':'); colon != std::string_view::npos) {
    address.host = std::string(rest.substr(0, colon));
    port_text = rest.substr(colon + 1);
  }
  if (address.host.empty()) throw std::invalid_argument("the host before ':' is empty");
  if (port_text.find('/') != std::string_view::npos) {
    throw std::invalid_argument("a UDP address has no path, only [HOST:]PORT");
  }
  const std::optional<uint16_t> port = parse_port_number(port_text);
  if (!port.has_value()) {
    throw std::invalid_argument(
        fmt::format("port '{}' is not a number within 1..65535", port_text));
  }
  address.port = *port;
  return address;
}

}  // namespace

std::string LiveInputAddress::text() const {
  if (const MqttUrl* mqtt = std::get_if<MqttUrl>(&where)) return mqtt->text();
  const auto& udp = std::get<UdpAddress>(where);
  if (udp.host.find(':') != std::string::npos)
    return fmt::format("udp://[{}]:{}", udp.host, udp.port);
  return fmt::format("udp://{}:{}", udp.host, udp.port);
}

std::optional<LiveInputAddress> parse_live_input_address(std::string_view text) {
  if (text.starts_with("mqtt://")) return LiveInputAddress{parse_mqtt_url(text)};
  constexpr std::string_view kUdp = "udp://";
  if (text.starts_with(kUdp)) return LiveInputAddress{parse_udp(text.substr(kUdp.size()))};
  return std::nullopt;
}

}  // namespace monocle
