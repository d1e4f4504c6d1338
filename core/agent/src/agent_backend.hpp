// Where an AgentInstance's calls go: straight into the plugin loaded in this
// process, or to a child process running it (isolation: process). The
// schedulers see only AgentInstance; this is the one seam between the two.
#ifndef MONOCLE_AGENT_AGENT_BACKEND_HPP
#define MONOCLE_AGENT_AGENT_BACKEND_HPP

#include "monocle/ontology/ontology.hpp"
#include "monocle/plugin/plugin_library.hpp"

#include <monocle/agent_abi.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace monocle {

// [agent strand] for the calls, [host-main] for construction and destruction,
// as AgentInstance's own contract. Implementations never throw from a call.
class AgentBackend {
 public:
  AgentBackend() = default;
  AgentBackend(const AgentBackend&) = delete;
  AgentBackend& operator=(const AgentBackend&) = delete;
  AgentBackend(AgentBackend&&) = delete;
  AgentBackend& operator=(AgentBackend&&) = delete;
  virtual ~AgentBackend() = default;
  // `foreign_cpu_ms` receives CPU spent for the call outside this thread (in
  // the runner), to be added to what the caller measured on its thread.
  virtual monocle_status evaluate_confidence(const monocle_frame& frame, float& confidence,
                                             double& foreign_cpu_ms) noexcept = 0;
  virtual monocle_status process(const monocle_frame& frame, monocle_result& result,
                                 double& foreign_cpu_ms) noexcept = 0;
  virtual monocle_status deliver(const monocle_message& message) noexcept = 0;
  [[nodiscard]] virtual bool listens() const noexcept = 0;
  // Text for the last non-OK status; never throws.
  [[nodiscard]] virtual std::string last_error() const noexcept = 0;
  // Fresh child processes started after one was lost.
  [[nodiscard]] virtual uint64_t restarts() const noexcept { return 0; }
};

// The validated parameters as create() takes them: views into `params`,
// which must outlive the result.
[[nodiscard]] inline std::vector<monocle_param_value> abi_param_values(
    const std::vector<ParamValue>& params) {
  std::vector<monocle_param_value> values;
  values.reserve(params.size());
  for (const ParamValue& param : params) {
    values.push_back(
        monocle_param_value{param.key.c_str(), param.type, param.number,
                            param.type == MONOCLE_PARAM_CHOICE ? param.text.c_str() : nullptr});
  }
  return values;
}

// Creates the agent in this process (create() with `host`, which must
// outlive the backend). Throws std::runtime_error when create() fails.
std::unique_ptr<AgentBackend> make_in_process_backend(std::shared_ptr<const PluginLibrary> plugin,
                                                      const monocle_host& host,
                                                      std::span<const monocle_param_value> params,
                                                      const std::string& id);

// [agent strand] Told when a runner was lost and is to be restarted, so the
// message space can say so: the reason, the frame, the restart's number.
using RestartNotice = std::function<void(const std::string& text, uint64_t frame)>;

// Starts the agent's runner and creates the agent in it; the plugin's
// host-service calls are forwarded to `host` (which must outlive the
// backend). The runner sets OpenCV's threads to `opencv_threads` as the host
// does in its own process (host.opencv_threads; 0: OpenCV's default).
// Throws std::runtime_error naming the plugin when that fails.
std::unique_ptr<AgentBackend> make_process_backend(std::shared_ptr<const PluginLibrary> plugin,
                                                   const monocle_host& host,
                                                   std::span<const monocle_param_value> params,
                                                   const AgentSettings& settings, int64_t epoch_ns,
                                                   int opencv_threads, RestartNotice notice);

}  // namespace monocle

#endif
