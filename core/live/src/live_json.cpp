#include "monocle/live/live_json.hpp"

#include <array>
#include <cmath>

namespace monocle {
namespace {

nlohmann::json optional_number(const std::optional<double>& value) {
  if (!value.has_value() || !std::isfinite(*value)) return nullptr;
  return *value;
}

// The JSON Schema Foxglove is given for /monocle/decision (a subset of
// decision_update(): what a panel plots).
nlohmann::json decision_schema() {
  const nlohmann::json number_or_null = {{"type", {"number", "null"}}};
  return {
      {"type", "object"},
      {"properties",
       {{"frame", {{"type", "integer"}}},
        {"t", {{"type", "number"}}},
        {"known", {{"type", "boolean"}}},
        {"obstacle", {{"type", "boolean"}}},
        {"agent", {{"type", {"string", "null"}}}},
        {"confidence", {{"type", "number"}}},
        {"ttc_s", number_or_null},
        {"distance_m", number_or_null},
        {"agents",
         {{"type", "array"},
          {"items",
           {{"type", "object"},
            {"properties",
             {{"id", {{"type", "string"}}},
              {"confidence", {{"type", "number"}}},
              {"ran", {{"type", "boolean"}}},
              {"obstacle", {{"type", {"boolean", "null"}}}}}}}}}},
        {"counters", {{"type", "object"}}}}},
  };
}

nlohmann::json message_schema() {
  return {{"type", "object"},
          {"properties",
           {{"frame", {{"type", "integer"}}},
            {"sender", {{"type", "string"}}},
            {"receiver", {{"type", "string"}}},
            {"performative", {{"type", "string"}}},
            {"concept", {{"type", "string"}}},
            {"content", {{"type", "string"}}},
            {"value", {{"type", "number"}}}}}};
}

// foxglove.CompressedImage (schemas/jsonschema/CompressedImage.json of
// foxglove/schemas, the fields Foxglove's Image panel reads).
nlohmann::json compressed_image_schema() {
  return {{"type", "object"},
          {"title", "foxglove.CompressedImage"},
          {"properties",
           {{"timestamp",
             {{"type", "object"},
              {"properties",
               {{"sec", {{"type", "integer"}, {"minimum", 0}}},
                {"nsec", {{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}}}}}}},
            {"frame_id", {{"type", "string"}}},
            {"data", {{"type", "string"}, {"contentEncoding", "base64"}}},
            {"format", {{"type", "string"}}}}}};
}

nlohmann::json channel(FoxgloveChannel id, const char* topic, const char* schema_name,
                       const nlohmann::json& schema) {
  return {{"id", static_cast<uint32_t>(id)},
          {"topic", topic},
          {"encoding", "json"},
          {"schemaName", schema_name},
          {"schemaEncoding", "jsonschema"},
          {"schema", schema.dump()}};
}

void append_le(std::string& out, uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xFFU));
}

}  // namespace

nlohmann::json decision_update(const DecisionView& view, const LiveCounters& counters) {
  nlohmann::json agents = nlohmann::json::array();
  for (const AgentView& agent : view.agents) {
    agents.push_back({{"id", agent.id},
                      {"confidence", agent.confidence},
                      {"ran", agent.ran},
                      {"obstacle", agent.obstacle.has_value() ? nlohmann::json(*agent.obstacle)
                                                              : nlohmann::json(nullptr)}});
  }
  return {{"type", "decision"},
          {"frame", view.frame},
          {"t", view.t},
          {"known", view.known},
          {"obstacle", view.obstacle},
          {"agent", view.agent.has_value() ? nlohmann::json(*view.agent) : nlohmann::json(nullptr)},
          {"confidence", view.confidence},
          {"ttc_s", optional_number(view.ttc_s)},
          {"distance_m", optional_number(view.distance_m)},
          {"agents", std::move(agents)},
          {"counters",
           {{"frames", counters.frames},
            {"obstacle_frames", counters.obstacle_frames},
            {"fps", counters.fps},
            {"dropped", counters.dropped},
            {"clients", counters.clients}}}};
}

nlohmann::json message_update(const Message& message) {
  return {{"type", "message"},
          {"frame", message.frame},
          {"sender", message.sender},
          {"receiver", message.receiver},
          {"performative", performative_name(message.performative)},
          {"concept", message.concept_name},
          {"content", message.content},
          {"value",
           std::isfinite(message.value) ? nlohmann::json(message.value) : nlohmann::json(nullptr)}};
}

nlohmann::json hello_update(const std::string& source, const std::vector<std::string>& agent_ids) {
  return {{"type", "hello"}, {"source", source}, {"agents", agent_ids}};
}

nlohmann::json foxglove_server_info(const std::string& session_id) {
  return {{"op", "serverInfo"},
          {"name", "monocle"},
          {"capabilities", nlohmann::json::array()},
          {"supportedEncodings", nlohmann::json::array()},
          {"metadata", nlohmann::json::object()},
          {"sessionId", session_id}};
}

nlohmann::json foxglove_advertise() {
  return {{"op", "advertise"},
          {"channels",
           {channel(FoxgloveChannel::decision, "/monocle/decision", "monocle.Decision",
                    decision_schema()),
            channel(FoxgloveChannel::image, "/monocle/image", "foxglove.CompressedImage",
                    compressed_image_schema()),
            channel(FoxgloveChannel::messages, "/monocle/messages", "monocle.Message",
                    message_schema())}}};
}

std::string foxglove_compressed_image(std::string_view jpeg, uint64_t timestamp_ns) {
  const nlohmann::json image = {
      {"timestamp", {{"sec", timestamp_ns / 1000000000U}, {"nsec", timestamp_ns % 1000000000U}}},
      {"frame_id", "camera"},
      {"format", "jpeg"},
      {"data", base64(jpeg)}};
  return image.dump();
}

std::string foxglove_message_data(uint32_t subscription, uint64_t timestamp_ns,
                                  std::string_view payload) {
  std::string frame;
  frame.reserve(13 + payload.size());
  frame.push_back(static_cast<char>(0x01));
  append_le(frame, subscription, 4);
  append_le(frame, timestamp_ns, 8);
  frame.append(payload);
  return frame;
}

std::string base64(std::string_view bytes) {
  static constexpr std::array<char, 64> kAlphabet = {
      'A', 'B', 'C', 'D', 'E', 'F', 'G', 'H', 'I', 'J', 'K', 'L', 'M', 'N', 'O', 'P',
      'Q', 'R', 'S', 'T', 'U', 'V', 'W', 'X', 'Y', 'Z', 'a', 'b', 'c', 'd', 'e', 'f',
      'g', 'h', 'i', 'j', 'k', 'l', 'm', 'n', 'o', 'p', 'q', 'r', 's', 't', 'u', 'v',
      'w', 'x', 'y', 'z', '0', '1', '2', '3', '4', '5', '6', '7', '8', '9', '+', '/'};
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t triple = (static_cast<uint8_t>(bytes[i]) << 16U) |
                            (static_cast<uint8_t>(bytes[i + 1]) << 8U) |
                            static_cast<uint8_t>(bytes[i + 2]);
    out.push_back(kAlphabet[(triple >> 18U) & 63U]);
    out.push_back(kAlphabet[(triple >> 12U) & 63U]);
    out.push_back(kAlphabet[(triple >> 6U) & 63U]);
    out.push_back(kAlphabet[triple & 63U]);
  }
  if (const size_t rest = bytes.size() - i; rest > 0) {
    const uint32_t triple = (static_cast<uint8_t>(bytes[i]) << 16U) |
                            (rest == 2 ? static_cast<uint8_t>(bytes[i + 1]) << 8U : 0U);
    out.push_back(kAlphabet[(triple >> 18U) & 63U]);
    out.push_back(kAlphabet[(triple >> 12U) & 63U]);
    out.push_back(rest == 2 ? kAlphabet[(triple >> 6U) & 63U] : '=');
    out.push_back('=');
  }
  return out;
}

}  // namespace monocle
