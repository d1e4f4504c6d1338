// How old the value of a live input (--imu or --odometry on an MQTT topic or
// a UDP port) was when a frame took it; the decision lines report it.
#ifndef MONOCLE_BASE_INPUT_AGE_HPP
#define MONOCLE_BASE_INPUT_AGE_HPP

#include <optional>

namespace monocle {

struct InputAge {
  bool live = false;            // the input is live (else a file, a fixed value or none)
  std::optional<double> age_s;  // none: nothing received within the timeout (unknown)
};

}  // namespace monocle

#endif
