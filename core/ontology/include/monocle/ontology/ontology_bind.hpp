// Checking the ontology against the plugins found and completing it with
// their declared defaults.
#ifndef MONOCLE_ONTOLOGY_ONTOLOGY_BIND_HPP
#define MONOCLE_ONTOLOGY_ONTOLOGY_BIND_HPP

#include "monocle/ontology/ontology.hpp"
#include "monocle/plugin/agent_schema.hpp"

#include <vector>

namespace monocle {

// Checks the enabled agents against the plugins found: agent ids that no
// plugin provides, parameters an agent does not declare, wrong types and
// ranges; then fills every declared parameter, logging the defaults applied.
// Throws InputError listing every problem found.
void bind_agents(Ontology& ontology, const std::vector<AgentSchema>& schemas);

}  // namespace monocle

#endif
