// Checking the ontology against the plugins found and completing it with
// their declared defaults.
#ifndef MONOCLE_ONTOLOGY_ONTOLOGY_BIND_HPP
#define MONOCLE_ONTOLOGY_ONTOLOGY_BIND_HPP

#include "monocle/ontology/ontology.hpp"
#include "monocle/plugin/agent_schema.hpp"

#include <string>
#include <vector>

namespace monocle {

// Checks the enabled agents against the plugins found: agent ids that no
// plugin provides, parameters an agent does not declare, wrong types and
// ranges; then fills every declared parameter, logging the defaults applied.
// Throws InputError listing every problem found.
void bind_agents(Ontology& ontology, const std::vector<AgentSchema>& schemas);

// Reads host.calibration, when set, into ontology.calibration and checks it
// against the plugins: an entry fitted for another version of its plugin is
// a warning naming both versions and is dropped (that agent's confidence is
// then used as stated); an active agent without an entry under the
// calibrated or fused arbiter is a warning too. Throws InputError for a
// missing or malformed file.
void bind_calibration(Ontology& ontology, const std::vector<AgentSchema>& schemas,
                      const std::vector<std::string>& active_ids);

}  // namespace monocle

#endif
