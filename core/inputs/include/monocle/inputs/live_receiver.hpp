// A transport that hands each payload it receives to a handler, on a thread
// of its own until destroyed: an MQTT subscription (Paho, reconnected with
// backoff while the broker is away) or a UDP socket (Boost.Asio), one
// datagram a payload. The handler must be safe to call from that thread.
#ifndef MONOCLE_INPUTS_LIVE_RECEIVER_HPP
#define MONOCLE_INPUTS_LIVE_RECEIVER_HPP

#include "monocle/hardware/live_value.hpp"
#include "monocle/inputs/live_input_address.hpp"

#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace monocle {

using PayloadHandler = std::function<void(std::string_view payload, SteadyClock::time_point)>;

class LiveReceiver {
 public:
  LiveReceiver() = default;
  LiveReceiver(const LiveReceiver&) = delete;
  LiveReceiver& operator=(const LiveReceiver&) = delete;
  LiveReceiver(LiveReceiver&&) = delete;
  LiveReceiver& operator=(LiveReceiver&&) = delete;
  virtual ~LiveReceiver() = default;  // stops receiving; the handler is not called afterwards
};

// Starts receiving at `address`; `name` is the input in the logs ("--imu
// mqtt://..."), `client_id` the MQTT client id (unused for UDP). An MQTT
// broker that is not there does not fail: the subscriber keeps trying.
// Throws std::runtime_error when a UDP port cannot be listened on (in use,
// a host that is not this machine's).
std::unique_ptr<LiveReceiver> start_receiver(const LiveInputAddress& address, std::string name,
                                             const std::string& client_id, PayloadHandler handler);

}  // namespace monocle

#endif
