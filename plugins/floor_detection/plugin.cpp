// The floor_detection plugin's single exported entry point.
#include "descriptor.hpp"
#include "floor_detection_agent.hpp"

MONOCLE_AGENT_PLUGIN(monocle::agents::floor_detection::FloorDetectionAgent,
                     monocle::agents::floor_detection::floor_detection_descriptor())
