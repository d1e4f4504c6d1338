// The optical_flow agent's static description: id, version and every declared
// parameter. Lives in the implementation library so tests can build Params
// from the same declared defaults the host would apply.
#ifndef MONOCLE_PLUGINS_OPTICAL_FLOW_DESCRIPTOR_HPP
#define MONOCLE_PLUGINS_OPTICAL_FLOW_DESCRIPTOR_HPP

#include <monocle/agent_abi.h>

namespace monocle::agents::optical_flow {

const monocle_agent_descriptor& optical_flow_descriptor() noexcept;

}  // namespace monocle::agents::optical_flow

#endif
