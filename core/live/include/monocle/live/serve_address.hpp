// Where `monocle run --serve` listens: "PORT" alone is the loopback
// (127.0.0.1:PORT), so nothing is reachable from the network unless a host
// is given ("0.0.0.0:8080", "[::1]:8080"). Port 0 picks a free one.
#ifndef MONOCLE_LIVE_SERVE_ADDRESS_HPP
#define MONOCLE_LIVE_SERVE_ADDRESS_HPP

#include <cstdint>
#include <string>

namespace monocle {

struct ServeAddress {
  std::string host = "127.0.0.1";  // an IPv4 or IPv6 literal, or "localhost"
  uint16_t port = 0;
};

// Throws std::invalid_argument saying what is wrong with `text` and what is
// expected; the caller names the flag.
ServeAddress parse_serve_address(const std::string& text);

}  // namespace monocle

#endif
