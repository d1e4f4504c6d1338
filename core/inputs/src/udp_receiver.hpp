// The UDP transport of a live input (Boost.Asio).
#ifndef MONOCLE_INPUTS_UDP_RECEIVER_HPP
#define MONOCLE_INPUTS_UDP_RECEIVER_HPP

#include "monocle/inputs/live_receiver.hpp"

namespace monocle {

std::unique_ptr<LiveReceiver> make_udp_receiver(const UdpAddress& address, PayloadHandler handler);

}  // namespace monocle

#endif
