#include "monocle/ontology/ontology.hpp"

#include <algorithm>

namespace monocle {

const char* arbiter_name(ArbiterKind kind) noexcept {
  switch (kind) {
    case ArbiterKind::calibrated:
      return "calibrated";
    case ArbiterKind::fused:
      return "fused";
    case ArbiterKind::most_confident:
      break;
  }
  return "most_confident";
}

std::vector<const AgentSettings*> Ontology::enabled_agents() const {
  std::vector<const AgentSettings*> enabled;
  for (const AgentSettings& agent : agents) {
    if (agent.enabled) enabled.push_back(&agent);
  }
  return enabled;
}

const AgentSettings* Ontology::find_agent(std::string_view id) const {
  const auto found = std::find_if(agents.begin(), agents.end(),
                                  [&](const AgentSettings& agent) { return agent.id == id; });
  return found != agents.end() ? &*found : nullptr;
}

}  // namespace monocle
