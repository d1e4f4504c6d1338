// The host's side of one agent in a child process: the runner started, the
// plugin's calls sent over the channel (wire.hpp) and their replies awaited
// with a deadline and a memory cap, the plugin's host-service calls handed
// to the host while it waits. Mechanism only: when to restart or quarantine
// is the agent room's policy (agent/src/remote_backend.cpp).
#ifndef MONOCLE_ISOLATION_REMOTE_AGENT_HPP
#define MONOCLE_ISOLATION_REMOTE_AGENT_HPP

#include "monocle/isolation/runner_process.hpp"
#include "monocle/isolation/shared_frames.hpp"

#include <monocle/agent_abi.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>

namespace monocle {

// What the plugin's host-service calls reach. Called on the thread that is
// waiting for the reply (the agent's strand), never concurrently.
class RemoteHostServices {
 public:
  RemoteHostServices() = default;
  RemoteHostServices(const RemoteHostServices&) = delete;
  RemoteHostServices& operator=(const RemoteHostServices&) = delete;
  RemoteHostServices(RemoteHostServices&&) = delete;
  RemoteHostServices& operator=(RemoteHostServices&&) = delete;
  virtual ~RemoteHostServices() = default;
  virtual void log(int32_t level, const char* text) noexcept = 0;
  virtual void post(const monocle_message& message) noexcept = 0;
};

struct RemoteCall {
  monocle_status status = MONOCLE_ERROR;
  double remote_cpu_ms = 0.0;  // the runner thread's CPU inside the plugin call
  double wall_ms = 0.0;        // from sending to the reply, as the host saw it
  bool lost = false;           // the runner is gone (crash, hang, memory): start a new one
  std::string error;           // the plugin's last_error, or why the runner was lost
};

struct RemoteAgentOptions {
  std::filesystem::path runner;  // the monocle-agent-runner executable
  std::filesystem::path plugin;  // the .so, as the host's catalog found it
  std::string agent_id;
  uint64_t memory_limit_bytes = 0;  // 0: no cap
  int opencv_threads = 0;  // host.opencv_threads, applied in the runner (0: OpenCV's default)
  std::chrono::milliseconds start_deadline{30000};  // for the runner to load the plugin and create
};

// [the agent's strand, or host-main at creation and destruction] One call at
// a time, as the AgentInstance contract promises.
class RemoteAgent {
 public:
  // Starts the runner and creates the agent in it. Throws std::runtime_error
  // naming the plugin when the runner cannot start, load it or create it.
  RemoteAgent(const RemoteAgentOptions& options, std::span<const monocle_param_value> params,
              int64_t epoch_ns, RemoteHostServices& services);
  RemoteAgent(const RemoteAgent&) = delete;
  RemoteAgent& operator=(const RemoteAgent&) = delete;
  RemoteAgent(RemoteAgent&&) = delete;
  RemoteAgent& operator=(RemoteAgent&&) = delete;
  // Sends destroy (the runner calls the plugin's destroy and leaves), then
  // reaps the runner, killing it after 1 s.
  ~RemoteAgent();

  RemoteCall evaluate_confidence(const FrameLease& frame, float& confidence,
                                 std::chrono::milliseconds deadline) noexcept;
  RemoteCall process(const FrameLease& frame, monocle_result& result,
                     std::chrono::milliseconds deadline) noexcept;
  // One-way: on_message has no reply. False when the runner is gone.
  bool deliver(const monocle_message& message) noexcept;
  [[nodiscard]] bool listens() const noexcept { return listens_; }
  [[nodiscard]] pid_t pid() const noexcept { return process_.pid(); }
  [[nodiscard]] uint32_t abi_version() const noexcept { return abi_version_; }

 private:
  // Sends `request` (the frame's descriptor attached when this runner has
  // not mapped its slot yet) and waits for the reply.
  RemoteCall call(const std::vector<char>& request, const FrameLease* frame, const char* name,
                  std::chrono::milliseconds deadline, float* confidence,
                  monocle_result* result) noexcept;
  // Loses the runner: kills and reaps it, says why.
  RemoteCall lose(std::string why) noexcept;

  RemoteAgentOptions options_;
  RemoteHostServices& services_;
  RunnerProcess process_;
  std::map<uint32_t, uint32_t> sent_generations_;  // slot -> generation this runner has
  uint32_t abi_version_ = 0;
  bool listens_ = false;
  bool lost_ = false;
  uint64_t calls_ = 0;
};

}  // namespace monocle

#endif
