// The JSON a live input sends, one sample per MQTT message or UDP datagram:
//   --imu       {"t": 12.5, "pitch_deg": -20.0, "roll_deg": 1.5}  (roll_deg optional)
//   --odometry  {"t": 12.5, "speed_mps": 0.8}
// t is the sender's time in seconds, kept for information only.
#ifndef MONOCLE_INPUTS_PAYLOAD_HPP
#define MONOCLE_INPUTS_PAYLOAD_HPP

#include "monocle/hardware/frame_source.hpp"

#include <string>
#include <string_view>
#include <variant>

namespace monocle {

template <class T>
struct Sample {
  double t = 0.0;  // the sender's
  T value{};
};

// A sample, or why the payload is refused: not JSON, not an object, a field
// missing or not a finite number, |pitch_deg| > 90, |roll_deg| > 180,
// |speed_mps| > 100 (as --pitch and --speed refuse them).
using OrientationPayload = std::variant<Sample<Orientation>, std::string>;
using SpeedPayload = std::variant<Sample<double>, std::string>;

[[nodiscard]] OrientationPayload parse_orientation_payload(std::string_view payload);
[[nodiscard]] SpeedPayload parse_speed_payload(std::string_view payload);

}  // namespace monocle

#endif
