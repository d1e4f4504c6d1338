// What the monocle_host a plugin is given points at. A plugin may keep that
// pointer, and a thread of its own may call a host service after destroy()
// (a bug, but not one the host may turn into a use-after-free): so the host
// table and this link are never freed, and the link's agent is cleared once
// the agent is destroyed, after which every service refuses the call.
#ifndef MONOCLE_AGENT_HOST_LINK_HPP
#define MONOCLE_AGENT_HOST_LINK_HPP

#include <monocle/agent_abi.h>

#include <shared_mutex>

namespace monocle {

class AgentInstance;

struct HostLink {
  monocle_host host{};  // host.host_data points at this link
  // Held shared by a service while it uses `agent`, exclusively while the
  // agent is unlinked: a service never sees an agent being destroyed.
  std::shared_mutex mutex;
  AgentInstance* agent = nullptr;  // [mutex] null once the agent is gone
};

// [host-main] A new link, kept until the process ends: a few dozen bytes per
// agent created (restarts included), never freed on purpose.
HostLink& new_host_link();

}  // namespace monocle

#endif
