// A TCP or UDP port as the command line writes it, shared by the addresses
// of --publish, --imu, --odometry and --serve.
#ifndef MONOCLE_BASE_PORT_NUMBER_HPP
#define MONOCLE_BASE_PORT_NUMBER_HPP

#include <cstdint>
#include <optional>
#include <string_view>

namespace monocle {

// The port `text` names, all of it digits within lowest..65535; none
// otherwise. `lowest` 0 admits port 0 where it means "any free port" (a
// listening socket, --serve); a port to reach is 1 or more.
[[nodiscard]] std::optional<uint16_t> parse_port_number(std::string_view text,
                                                        uint16_t lowest = 1) noexcept;

}  // namespace monocle

#endif
