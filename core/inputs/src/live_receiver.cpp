#include "monocle/inputs/live_receiver.hpp"

#include "mqtt_subscriber.hpp"
#include "udp_receiver.hpp"

namespace monocle {

std::unique_ptr<LiveReceiver> start_receiver(const LiveInputAddress& address, std::string name,
                                             const std::string& client_id, PayloadHandler handler) {
  if (const MqttUrl* mqtt = std::get_if<MqttUrl>(&address.where)) {
    return make_mqtt_subscriber(*mqtt, std::move(name), client_id, std::move(handler));
  }
  return make_udp_receiver(std::get<UdpAddress>(address.where), std::move(handler));
}

}  // namespace monocle
