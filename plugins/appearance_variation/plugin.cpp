// The appearance_variation plugin's single exported entry point.
#include "appearance_variation_agent.hpp"
#include "descriptor.hpp"

MONOCLE_AGENT_PLUGIN(monocle::agents::appearance_variation::AppearanceVariationAgent,
                     monocle::agents::appearance_variation::appearance_variation_descriptor())
