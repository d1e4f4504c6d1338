// The topics and payloads of --publish under its prefix (docs/mqtt.md):
//   PREFIX/decision     each frame's decision line, byte for byte the JSONL line
//   PREFIX/agents/ID    each agent's report of the frame, with "frame" and "t"
//   PREFIX/messages     each message of the message space, as --messages records it
//   PREFIX/status       retained: {"state": "running" | "stopped" | "lost", "config_digest"}
#ifndef MONOCLE_PUBLISH_TOPICS_HPP
#define MONOCLE_PUBLISH_TOPICS_HPP

#include "monocle/messages/message_space.hpp"
#include "monocle/publish/outgoing_queue.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace monocle {

// The decision and one message per agent of `line` (a decision line).
std::vector<Outgoing> decision_publications(const std::string& prefix, const nlohmann::json& line);
Outgoing message_publication(const std::string& prefix, const Message& message);
// Retained. `state` is running or stopped; the broker's last will says lost.
Outgoing status_publication(const std::string& prefix, const std::string& state,
                            const std::string& config_digest);

}  // namespace monocle

#endif
