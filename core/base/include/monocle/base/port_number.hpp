// A TCP or UDP port as the command line writes it, shared by the addresses
// of --publish, --imu and --odometry.
#ifndef MONOCLE_BASE_PORT_NUMBER_HPP
#define MONOCLE_BASE_PORT_NUMBER_HPP

#include <cstdint>
#include <optional>
#include <string_view>

namespace monocle {

// The port `text` names, all of it digits within 1..65535; none otherwise.
[[nodiscard]] std::optional<uint16_t> parse_port_number(std::string_view text) noexcept;

}  // namespace monocle

#endif
