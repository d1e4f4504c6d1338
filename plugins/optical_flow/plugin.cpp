// The plugin's single exported entry point for the optical_flow agent.
#include "descriptor.hpp"
#include "optical_flow_agent.hpp"

#include <monocle/sdk/agent_plugin.hpp>

MONOCLE_AGENT_PLUGIN(monocle::agents::optical_flow::OpticalFlowAgent,
                     monocle::agents::optical_flow::optical_flow_descriptor())
