// One live agent: RAII over the plugin's monocle_agent handle, the host
// services table handed to it, and the fault bookkeeping that contains a
// misbehaving agent (errors skip its result for the frame; a fatal status or
// too many failures in a row quarantine it for the rest of the run). Its
// calls go to a backend: the plugin in this process, or a child process
// running it (isolation: process, src/remote_backend.cpp), which is
// restarted when lost; the schedulers cannot tell the two apart.
#ifndef MONOCLE_AGENT_AGENT_INSTANCE_HPP
#define MONOCLE_AGENT_AGENT_INSTANCE_HPP

#include "monocle/messages/message_space.hpp"
#include "monocle/ontology/ontology.hpp"
#include "monocle/plugin/plugin_library.hpp"

#include <monocle/agent_abi.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace monocle {

struct HostLink;

class AgentBackend;

struct CallOutcome {
  bool ok = false;
  double cpu_ms = 0.0;
  // From the call to its return as the calling thread saw it: with waits,
  // preemption and, out of process, the channel (the live latency bound,
  // output/latency_bound.hpp, is in wall time).
  double wall_ms = 0.0;
  std::string error;  // empty when ok
};

class AgentInstance {
 public:
  // [host-main] Creates the agent through the plugin with the validated
  // parameters of `settings`, in this process or in a runner of its own as
  // settings.isolation says. With `learned_state` (the run's --learned-state
  // folder) and a plugin of ABI revision 3 or later, creates
  // <learned_state>/<agent id>/ first and offers it as the host's state_dir
  // (in process only: a runner offers no state_dir); an older plugin would
  // not ask, so nothing is created for it. In its own process the agent's
  // OpenCV calls use `opencv_threads` threads (host.opencv_threads, which
  // the host applies to its own process; 0: OpenCV's default). Throws
  // std::runtime_error naming the agent and plugin when create() fails, the
  // runner cannot start or the folder cannot be created.
  AgentInstance(std::shared_ptr<const PluginLibrary> plugin, const AgentSettings& settings,
                MessageSpace& messages, int quarantine_after,
                const std::optional<std::filesystem::path>& learned_state = std::nullopt,
                int opencv_threads = 0);
  AgentInstance(const AgentInstance&) = delete;
  AgentInstance& operator=(const AgentInstance&) = delete;
  AgentInstance(AgentInstance&&) = delete;
  AgentInstance& operator=(AgentInstance&&) = delete;
  ~AgentInstance();  // [host-main] destroy(); the plugin stays loaded

  // [agent strand] The cheap confidence check. On failure `confidence` is 0.
  CallOutcome evaluate_confidence(const monocle_frame& frame, float& confidence) noexcept;
  // [agent strand] The full estimation into `result` (zero-filled here first).
  CallOutcome process(const monocle_frame& frame, monocle_result& result) noexcept;
  // [agent strand] Delivers one message if the agent listens to messages.
  void deliver(const Message& message) noexcept;

  [[nodiscard]] const std::string& id() const noexcept { return id_; }
  // What the agent reads of a frame beyond `gray` (AgentSchema::reads).
  [[nodiscard]] uint32_t reads() const noexcept;
  [[nodiscard]] double weight() const noexcept { return weight_; }
  [[nodiscard]] int min_period() const noexcept { return min_period_; }
  [[nodiscard]] int max_period() const noexcept { return max_period_; }
  [[nodiscard]] bool quarantined() const noexcept { return quarantined_; }
  [[nodiscard]] std::string quarantine_reason() const;
  // [host-main or agent strand] Stops the agent being called for the rest of
  // the run (e.g. the watchdog found it overrunning), telling the message
  // space why. Only the first quarantine counts; returns whether this was it.
  bool quarantine(const std::string& reason, uint64_t frame) noexcept;
  [[nodiscard]] uint64_t failures() const noexcept { return failures_ + lost_calls_.load(); }
  // [host-main] A call that never returned and was abandoned (the schedule's
  // hang guard) counts as a failure too.
  void count_lost_call() noexcept { lost_calls_.fetch_add(1); }
  // [host-main, after the run] New child processes started after one was lost.
  [[nodiscard]] uint64_t restarts() const noexcept;
  [[nodiscard]] IsolationKind isolation() const noexcept { return isolation_; }
  // The folder offered as state_dir, empty when none was.
  [[nodiscard]] const std::string& state_dir() const noexcept { return state_dir_; }

 private:
  // Bookkeeping after a call into the plugin; returns the outcome to report.
  // `consecutive` is the failure streak of that kind of call: a working
  // confidence check must not hide a process() that fails every frame.
  CallOutcome account(monocle_status status, double cpu_ms, const char* call, uint64_t frame,
                      int& consecutive) noexcept;
  [[nodiscard]] std::string plugin_error_text() const noexcept;
  void post_restart_notice(const std::string& text, uint64_t frame) noexcept;

  static void host_log(const monocle_host* self, int32_t level, const char* message);
  static monocle_status host_post(const monocle_host* self, const monocle_message* message);
  static int64_t host_now_ns(const monocle_host* self);
  static const char* host_state_dir(const monocle_host* self);

  std::shared_ptr<const PluginLibrary> plugin_;  // keeps the code loaded
  std::string id_;
  double weight_;
  int min_period_;
  int max_period_;
  MessageSpace& messages_;
  int quarantine_after_;
  IsolationKind isolation_;
  std::string state_dir_;  // absolute; empty: the run keeps no state for this agent
  // What the plugin's host pointer points at: never freed, unlinked from
  // this instance once the agent is destroyed (src/host_link.hpp).
  HostLink& link_;
  std::unique_ptr<AgentBackend> backend_;  // holds the plugin's agent
  int consecutive_evaluate_failures_ = 0;
  int consecutive_process_failures_ = 0;
  uint64_t failures_ = 0;
  std::atomic<uint64_t> lost_calls_ = 0;
  std::atomic<bool> quarantined_ = false;
  mutable std::mutex quarantine_mutex_;  // the reason may be set from two threads
  std::string quarantine_reason_;
  std::chrono::steady_clock::time_point epoch_ = std::chrono::steady_clock::now();
};

}  // namespace monocle

#endif
