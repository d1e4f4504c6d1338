// The MQTT transport of a live input (Paho's async client).
#ifndef MONOCLE_INPUTS_MQTT_SUBSCRIBER_HPP
#define MONOCLE_INPUTS_MQTT_SUBSCRIBER_HPP

#include "monocle/inputs/live_receiver.hpp"

namespace monocle {

std::unique_ptr<LiveReceiver> make_mqtt_subscriber(const MqttUrl& url, std::string name,
                                                   const std::string& client_id,
                                                   PayloadHandler handler);

}  // namespace monocle

#endif
