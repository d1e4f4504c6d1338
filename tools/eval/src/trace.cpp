#include "monocle/eval/trace.hpp"

#include "monocle/base/diagnostics.hpp"

#include <fstream>
#include <limits>

namespace monocle {
namespace {

std::optional<double> optional_number(const nlohmann::json& object, const char* key) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

AgentTrace agent_of(const nlohmann::json& json) {
  AgentTrace agent;
  agent.confidence = json.value("confidence", 0.0);
  agent.ran = json.value("ran", false);
  agent.calibrated_confidence = optional_number(json, "calibrated_confidence");
  agent.distance_m = optional_number(json, "distance_m");
  agent.ttc_s = optional_number(json, "ttc_s");
  if (const auto it = json.find("obstacle"); it != json.end() && it->is_boolean())
    agent.obstacle = it->get<bool>();
  if (const auto it = json.find("region"); it != json.end() && it->is_array() && it->size() == 4) {
    agent.region = std::array<int, 4>{(*it)[0].get<int>(), (*it)[1].get<int>(), (*it)[2].get<int>(),
                                      (*it)[3].get<int>()};
  }
  if (const auto it = json.find("foe"); it != json.end() && it->is_array() && it->size() == 2) {
    agent.foe = std::array<double, 2>{(*it)[0].get<double>(), (*it)[1].get<double>()};
  }
  if (const auto it = json.find("free_space_m"); it != json.end() && it->is_array()) {
    for (const auto& bin : *it) {
      agent.free_space_m.push_back(bin.is_number() ? bin.get<float>()
                                                   : std::numeric_limits<float>::infinity());
    }
  }
  return agent;
}

}  // namespace

FrameTrace frame_trace_of(const nlohmann::json& json) {
  FrameTrace frame;
  frame.frame = json.at("frame").get<uint64_t>();
  frame.t = json.at("t").get<double>();
  frame.obstacle = json.at("obstacle").get<bool>();
  if (json.at("agent").is_string()) frame.agent = json.at("agent").get<std::string>();
  frame.confidence = json.value("confidence", 0.0);
  frame.ttc_s = optional_number(json, "ttc_s");
  frame.distance_m = optional_number(json, "distance_m");
  // Schema 1 lines have no "decision": unknown was "no agent chosen" there.
  if (const auto it = json.find("decision"); it != json.end() && it->is_string()) {
    frame.known = it->get<std::string>() != "unknown";
  } else {
    frame.known = frame.agent.has_value();
  }
  for (const auto& [id, agent] : json.at("agents").items()) frame.agents[id] = agent_of(agent);
  return frame;
}

std::vector<FrameTrace> read_decision_trace(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError({Diagnostic{file, {}, "cannot open the decisions file"}});
  std::vector<FrameTrace> trace;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    try {
      trace.push_back(frame_trace_of(nlohmann::json::parse(line)));
    } catch (const nlohmann::json::exception& error) {
      throw InputError({Diagnostic{file, SourceMark{number, 0},
                                   std::string("not a decision line: ") + error.what()}});
    }
  }
  return trace;
}

std::vector<FrameOutcome> outcomes_of(const std::vector<FrameTrace>& trace) {
  std::vector<FrameOutcome> outcomes;
  for (const FrameTrace& frame : trace) {
    if (frame.frame >= outcomes.size()) outcomes.resize(frame.frame + 1);
    outcomes[frame.frame] =
        FrameOutcome{frame.known, frame.obstacle, frame.ttc_s, frame.distance_m};
  }
  return outcomes;
}

}  // namespace monocle
