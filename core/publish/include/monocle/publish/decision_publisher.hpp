// What the session hands to a publisher (--publish): every decision, the
// message space's messages, and the run's start and end. The publisher owns
// the connection; whatever happens to it, these calls never block the run.
// One implementation today, MQTT (mqtt_publisher.hpp); its client library
// stays inside this room.
#ifndef MONOCLE_PUBLISH_DECISION_PUBLISHER_HPP
#define MONOCLE_PUBLISH_DECISION_PUBLISHER_HPP

#include "monocle/messages/message_space.hpp"
#include "monocle/output/run_summary.hpp"

#include <nlohmann/json.hpp>

#include <memory>

namespace monocle {

class DecisionPublisher {
 public:
  DecisionPublisher() = default;
  DecisionPublisher(const DecisionPublisher&) = delete;
  DecisionPublisher& operator=(const DecisionPublisher&) = delete;
  DecisionPublisher(DecisionPublisher&&) = delete;
  DecisionPublisher& operator=(DecisionPublisher&&) = delete;
  virtual ~DecisionPublisher() = default;

  // [host-main] One frame's decision line (output/decision_json.hpp), the
  // object the JSONL file holds for it. Queues and returns.
  virtual void publish_decision(const nlohmann::json& line) = 0;
  // [before the run] The message space's messages go through this sink.
  virtual std::shared_ptr<MessageSink> message_sink() = 0;
  // [host-main, once] Says the run stopped, sends what is still queued
  // (waiting a bounded time, and not at all for a broker that is away),
  // disconnects, and returns what was sent and dropped.
  virtual PublishAccount finish() = 0;
};

}  // namespace monocle

#endif
