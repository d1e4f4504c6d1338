// The appearance_distance plugin's single exported entry point.
#include "appearance_distance_agent.hpp"
#include "descriptor.hpp"

MONOCLE_AGENT_PLUGIN(monocle::agents::appearance_distance::AppearanceDistanceAgent,
                     monocle::agents::appearance_distance::appearance_distance_descriptor())
