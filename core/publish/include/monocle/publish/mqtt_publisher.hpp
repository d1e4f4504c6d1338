// --publish mqtt://HOST:PORT/PREFIX: decisions, agents' reports, messages
// and a retained status (topics.hpp) sent to an MQTT broker with the
// Eclipse Paho C++ client, from a thread of its own. The session's thread
// only queues (outgoing_queue.hpp: bounded, the oldest dropped when full),
// so a slow, absent or vanished broker never slows the run: at the start it
// is warned about once and connected to when it appears; after a loss it is
// reconnected to with a backoff from 0.25 s doubling to 2 s. The broker
// keeps {"state":"lost"} as the last will, which it publishes (retained)
// if monocle vanishes without saying "stopped".
#ifndef MONOCLE_PUBLISH_MQTT_PUBLISHER_HPP
#define MONOCLE_PUBLISH_MQTT_PUBLISHER_HPP

#include "monocle/base/mqtt_url.hpp"
#include "monocle/publish/decision_publisher.hpp"

#include <chrono>
#include <memory>
#include <string>

namespace monocle {

struct MqttPublishOptions {
  MqttUrl url;                   // its topic is the prefix
  int qos = 1;                   // 0, 1 or 2, for every topic
  std::string client_id;         // empty: "monocle-<pid>"
  size_t queue_capacity = 1000;  // messages waiting for the broker, at most
  std::string config_digest;     // what the status says (config_digest.hpp)
  // How long finish() may wait for the broker to take what is still queued.
  std::chrono::milliseconds finish_timeout{5000};
};

// Starts connecting at once, in the background. Throws std::invalid_argument
// for a QoS other than 0..2, a queue of no room, or an address the client
// library refuses.
std::unique_ptr<DecisionPublisher> make_mqtt_publisher(const MqttPublishOptions& options);

}  // namespace monocle

#endif
