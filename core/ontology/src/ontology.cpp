#include "monocle/ontology/ontology.hpp"

#include <algorithm>

namespace monocle {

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
