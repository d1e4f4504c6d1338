// The plugin's one exported symbol, monocle_agent_entry_v1, for {{ClassName}}.
// Kept apart from the agent's code so the unit tests can link that code
// without a second entry point.
#include "agent.hpp"

MONOCLE_AGENT_PLUGIN({{name}}::{{ClassName}}, {{name}}::kDescriptor)
