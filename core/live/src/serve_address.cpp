#include "monocle/live/serve_address.hpp"

#include "monocle/base/port_number.hpp"

#include <boost/asio/ip/address.hpp>

#include <optional>
#include <stdexcept>

namespace monocle {
namespace {

uint16_t parse_port(const std::string& text, const std::string& whole) {
  const std::optional<uint16_t> port = parse_port_number(text, 0);  // 0: any free port
  if (!port.has_value()) {
    throw std::invalid_argument("'" + whole +
                                "': the port must be a number from 0 to 65535 (0: any free port)");
  }
  return *port;
}

}  // namespace

ServeAddress parse_serve_address(const std::string& text) {
  const std::string expected = "; expected PORT, HOST:PORT or [IPv6]:PORT, e.g. 127.0.0.1:8080";
  ServeAddress address;
  const size_t colon = text.rfind(':');
  if (colon == std::string::npos) {
    address.port = parse_port(text, text);
    return address;
  }
  std::string host = text.substr(0, colon);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
  }
  if (host.empty()) throw std::invalid_argument("'" + text + "': the host is empty" + expected);
  if (host != "localhost") {
    boost::system::error_code error;
    boost::asio::ip::make_address(host, error);
    if (error) {
      throw std::invalid_argument("'" + text + "': '" + host + "' is not an IP address" + expected);
    }
  }
  address.host = host == "localhost" ? "127.0.0.1" : host;
  address.port = parse_port(text.substr(colon + 1), text);
  return address;
}

}  // namespace monocle
