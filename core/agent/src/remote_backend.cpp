// An agent in a child process (isolation: process), and the policy around
// its loss: a crash, a call past its deadline or memory past its cap is one
// failed call; the runner is restarted with backoff, up to restart.max
// times, and then the call reports MONOCLE_ERROR_FATAL, which quarantines
// the agent (AgentInstance::account).
#include "agent_backend.hpp"

#include "monocle/agent/call_deadline.hpp"
#include "monocle/isolation/remote_agent.hpp"
#include "monocle/isolation/shared_frames.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <thread>
#include <vector>

namespace monocle {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

constexpr uint64_t kMiB = uint64_t{1024} * 1024;

class ForwardedServices final : public RemoteHostServices {
 public:
  explicit ForwardedServices(const monocle_host& host) : host_(host) {}
  void log(int32_t level, const char* text) noexcept override { host_.log(&host_, level, text); }
  void post(const monocle_message& message) noexcept override {
    (void)host_.post_message(&host_, &message);
  }

 private:
  const monocle_host& host_;
};

class ProcessBackend final : public AgentBackend {
 public:
  ProcessBackend(std::shared_ptr<const PluginLibrary> plugin, const monocle_host& host,
                 AgentSettings settings, int64_t epoch_ns, int opencv_threads, RestartNotice notice)
      : plugin_(std::move(plugin)),
        settings_(std::move(settings)),
        epoch_ns_(epoch_ns),
        notice_(std::move(notice)),
        services_(host),
        arena_(FrameArena::shared()) {
    options_.runner = runner_executable();
    options_.plugin = plugin_->file();
    options_.agent_id = settings_.id;
    options_.memory_limit_bytes = static_cast<uint64_t>(settings_.memory_limit_mb) * kMiB;
    options_.opencv_threads = opencv_threads;
    start();  // throws: a runner that cannot start at all is bad set-up
  }

  monocle_status evaluate_confidence(const monocle_frame& frame, float& confidence,
                                     double& foreign_cpu_ms) noexcept override {
    confidence = 0.0F;
    if (!running(frame.sequence)) return MONOCLE_ERROR_FATAL;
    note_timestamp(frame.timestamp_s);
    try {
      const std::unique_ptr<FrameLease> lease = arena_->publish(frame);
      const RemoteCall outcome =
          remote_->evaluate_confidence(*lease, confidence, evaluate_clock_.deadline(period_s_));
      return settle(outcome, evaluate_clock_, "evaluate_confidence", frame.sequence,
                    foreign_cpu_ms);
    } catch (const std::exception& error) {
      last_error_ = std::string("cannot share the frame: ") + error.what();
      return MONOCLE_ERROR;
    }
  }

  monocle_status process(const monocle_frame& frame, monocle_result& result,
                         double& foreign_cpu_ms) noexcept override {
    if (!running(frame.sequence)) return MONOCLE_ERROR_FATAL;
    try {
      const std::unique_ptr<FrameLease> lease = arena_->publish(frame);
      const RemoteCall outcome =
          remote_->process(*lease, result, process_clock_.deadline(period_s_));
      return settle(outcome, process_clock_, "process", frame.sequence, foreign_cpu_ms);
    } catch (const std::exception& error) {
      last_error_ = std::string("cannot share the frame: ") + error.what();
      return MONOCLE_ERROR;
    }
  }

  monocle_status deliver(const monocle_message& message) noexcept override {
    if (!running(message.frame)) return MONOCLE_ERROR;
    // A lost runner is noticed by the next call, which says how it ended.
    return remote_->deliver(message) ? MONOCLE_OK : MONOCLE_ERROR;
  }

  [[nodiscard]] bool listens() const noexcept override { return listens_; }
  [[nodiscard]] std::string last_error() const noexcept override {
    try {
      return last_error_.empty() ? std::string("(no error text)") : last_error_;
    } catch (...) {
      return {};
    }
  }
  [[nodiscard]] uint64_t restarts() const noexcept override { return restarts_; }

 private:
  void start() {
    const std::vector<monocle_param_value> values = abi_param_values(settings_.params);
    remote_ = std::make_unique<RemoteAgent>(options_, values, epoch_ns_, services_);
    listens_ = remote_->listens();
    evaluate_clock_.restarted();
    process_clock_.restarted();
    spdlog::debug("agent '{}': running in process {} ({})", settings_.id, remote_->pid(),
                  options_.runner.string());
  }

  // Makes sure a runner serves the next call: restarts a lost one after its
  // backoff. False once restart.max is used up (the agent is quarantined by
  // then; nothing should call it).
  bool running(uint64_t frame) noexcept {
    while (!remote_) {
      if (restarts_ >= static_cast<uint64_t>(settings_.restart.max)) return false;
      const double backoff_s =
          settings_.restart.backoff_s * std::pow(2.0, static_cast<double>(restarts_));
      std::this_thread::sleep_for(std::chrono::duration<double>(backoff_s));
      ++restarts_;
      const Clock::time_point start = Clock::now();
      try {
        start_runner();
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        spdlog::warn("agent '{}': restarted in a new process ({} of {}) in {:.0f} ms", settings_.id,
                     restarts_, settings_.restart.max, ms);
        notice_(
            fmt::format("restarted in a new process ({} of {}), {} ready in {:.0f} ms", restarts_,
                        settings_.restart.max, plugin_->file().filename().string(), ms),
            frame);
      } catch (const std::exception& error) {
        last_error_ = std::string("restart failed: ") + error.what();
        spdlog::error("agent '{}': {}", settings_.id, last_error_);
        remote_.reset();
      }
    }
    return true;
  }

  void start_runner() { start(); }

  void note_timestamp(double timestamp_s) {
    if (last_timestamp_.has_value() && timestamp_s > *last_timestamp_) {
      const double step = timestamp_s - *last_timestamp_;
      period_s_ = period_s_.has_value() ? *period_s_ + 0.1 * (step - *period_s_) : step;
    }
    last_timestamp_ = timestamp_s;
  }

  monocle_status settle(const RemoteCall& outcome, CallDeadline& clock, const char* call,
                        uint64_t frame, double& foreign_cpu_ms) {
    foreign_cpu_ms = outcome.remote_cpu_ms;
    if (!outcome.lost) {
      clock.record(outcome.wall_ms);
      if (outcome.status != MONOCLE_OK) last_error_ = outcome.error;
      return outcome.status;
    }
    remote_.reset();  // reaped already; the next call starts a new one
    const bool exhausted = restarts_ >= static_cast<uint64_t>(settings_.restart.max);
    last_error_ = exhausted
                      ? fmt::format("{} ({}); restart.max {} used up", outcome.error,
                                    plugin_->file().filename().string(), settings_.restart.max)
                      : fmt::format("{} ({}); restarting in {:.1f} s", outcome.error,
                                    plugin_->file().filename().string(),
                                    settings_.restart.backoff_s *
                                        std::pow(2.0, static_cast<double>(restarts_)));
    spdlog::debug("agent '{}': frame {}: {}() lost its process", settings_.id, frame, call);
    if (!exhausted) notice_(last_error_, frame);
    return exhausted ? MONOCLE_ERROR_FATAL : MONOCLE_ERROR;
  }

  std::shared_ptr<const PluginLibrary> plugin_;
  AgentSettings settings_;
  int64_t epoch_ns_;
  RestartNotice notice_;
  ForwardedServices services_;
  std::shared_ptr<FrameArena> arena_;
  RemoteAgentOptions options_;
  std::unique_ptr<RemoteAgent> remote_;  // null while lost
  bool listens_ = false;
  uint64_t restarts_ = 0;
  std::string last_error_;
  CallDeadline evaluate_clock_;
  CallDeadline process_clock_;
  std::optional<double> last_timestamp_;
  std::optional<double> period_s_;
};

}  // namespace

std::unique_ptr<AgentBackend> make_process_backend(std::shared_ptr<const PluginLibrary> plugin,
                                                   const monocle_host& host,
                                                   std::span<const monocle_param_value> /*params*/,
                                                   const AgentSettings& settings, int64_t epoch_ns,
                                                   int opencv_threads, RestartNotice notice) {
  return std::make_unique<ProcessBackend>(std::move(plugin), host, settings, epoch_ns,
                                          opencv_threads, std::move(notice));
}

}  // namespace monocle
