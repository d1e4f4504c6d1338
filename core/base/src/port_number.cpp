#include "monocle/base/port_number.hpp"

#include <charconv>

namespace monocle {

std::optional<uint16_t> parse_port_number(std::string_view text, uint16_t lowest) noexcept {
  unsigned port = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), port);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || port < lowest ||
      port > 65535) {
    return std::nullopt;
  }
  return static_cast<uint16_t>(port);
}

}  // namespace monocle
