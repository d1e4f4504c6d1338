#include "monocle/publish/topics.hpp"

#include "monocle/messages/message_sinks.hpp"

#include <string>
#include <utility>

namespace monocle {
namespace {

// As the decisions file writes its lines (base/json_lines_writer.cpp), so a
// published decision is the same bytes as the file's line.
std::string payload_of(const nlohmann::json& object) {
  return object.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace

std::vector<Outgoing> decision_publications(const std::string& prefix, const nlohmann::json& line) {
  std::vector<Outgoing> out;
  out.push_back(Outgoing{prefix + "/decision", payload_of(line), false});
  const auto agents = line.find("agents");
  if (agents == line.end() || !agents->is_object()) return out;
  for (const auto& [id, report] : agents->items()) {
    nlohmann::json payload = report;
    payload["frame"] = line.value("frame", nlohmann::json());
    payload["t"] = line.value("t", nlohmann::json());
    std::string topic = prefix;
    topic.append("/agents/").append(id);
    out.push_back(Outgoing{std::move(topic), payload_of(payload), false});
  }
  return out;
}

Outgoing message_publication(const std::string& prefix, const Message& message) {
  return Outgoing{prefix + "/messages", payload_of(to_json(message)), false};
}

Outgoing status_publication(const std::string& prefix, const std::string& state,
                            const std::string& config_digest) {
  return Outgoing{prefix + "/status",
                  payload_of({{"state", state}, {"config_digest", config_digest}}), true};
}

}  // namespace monocle
