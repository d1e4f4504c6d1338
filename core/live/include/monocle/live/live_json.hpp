// What the live view sends, as JSON: the page's updates and the Foxglove
// WebSocket protocol's messages (foxglove.websocket.v1, docs/live-view.md).
#ifndef MONOCLE_LIVE_LIVE_JSON_HPP
#define MONOCLE_LIVE_LIVE_JSON_HPP

#include "monocle/messages/message_space.hpp"
#include "monocle/view/decision_view.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace monocle {

// The run's counters as the page shows them.
struct LiveCounters {
  uint64_t frames = 0;
  uint64_t obstacle_frames = 0;
  double fps = 0.0;      // frames per second of wall time so far
  uint64_t dropped = 0;  // updates not delivered to a client (slow or gone)
  uint64_t clients = 0;  // connected now
};

// {"type":"decision", frame, t, known, obstacle, agent, confidence, ttc_s,
// distance_m, agents: [{id, confidence, ran, obstacle}], counters}. Also the
// payload of Foxglove's /monocle/decision channel.
nlohmann::json decision_update(const DecisionView& view, const LiveCounters& counters);
// {"type":"message", frame, sender, receiver, performative, concept, content, value}
nlohmann::json message_update(const Message& message);
// {"type":"hello", source, agents}: the first thing a page is sent.
nlohmann::json hello_update(const std::string& source, const std::vector<std::string>& agent_ids);

// Foxglove channels, in the advertise message's ids.
enum class FoxgloveChannel : uint32_t { decision = 1, image = 2, messages = 3 };
nlohmann::json foxglove_server_info(const std::string& session_id);
nlohmann::json foxglove_advertise();
// foxglove.CompressedImage as JSON: timestamp, frame_id, format, data (base64).
std::string foxglove_compressed_image(std::string_view jpeg, uint64_t timestamp_ns);
// The binary Message Data frame: opcode 0x01, subscription id (u32 LE),
// timestamp (u64 LE, ns), payload.
std::string foxglove_message_data(uint32_t subscription, uint64_t timestamp_ns,
                                  std::string_view payload);

std::string base64(std::string_view bytes);

}  // namespace monocle

#endif
