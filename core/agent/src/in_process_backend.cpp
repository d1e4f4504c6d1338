// The agent's plugin called directly, on the caller's thread: today's path,
// the fastest, and the one a crashing plugin takes the host down with.
#include "agent_backend.hpp"

#include "monocle/base/printable_text.hpp"

#include <spdlog/spdlog.h>

#include <exception>
#include <stdexcept>
#include <string>

namespace monocle {
namespace {

class InProcessBackend final : public AgentBackend {
 public:
  InProcessBackend(std::shared_ptr<const PluginLibrary> plugin, const monocle_host& host,
                   std::span<const monocle_param_value> params, const std::string& id)
      : plugin_(std::move(plugin)) {
    monocle_status status = MONOCLE_ERROR;
    try {
      status = plugin_->api().create(&host, params.data(), static_cast<uint32_t>(params.size()),
                                     &handle_);
    } catch (...) {
      status = MONOCLE_ERROR;
      handle_ = nullptr;
    }
    if (status != MONOCLE_OK || handle_ == nullptr) {
      throw std::runtime_error("agent '" + id + "' (" + plugin_->file().string() +
                               "): create() failed with status " + std::to_string(status) +
                               "; see the agent's log lines above");
    }
  }
  InProcessBackend(const InProcessBackend&) = delete;
  InProcessBackend& operator=(const InProcessBackend&) = delete;
  InProcessBackend(InProcessBackend&&) = delete;
  InProcessBackend& operator=(InProcessBackend&&) = delete;
  ~InProcessBackend() override {
    try {
      plugin_->api().destroy(handle_);
    } catch (...) {
      spdlog::error("agent plugin {}: destroy() threw; ignored", plugin_->file().string());
    }
  }

  monocle_status evaluate_confidence(const monocle_frame& frame, float& confidence,
                                     double& /*foreign_cpu_ms*/) noexcept override {
    return guarded("evaluate_confidence", [&] {
      return plugin_->api().evaluate_confidence(handle_, &frame, &confidence);
    });
  }

  monocle_status process(const monocle_frame& frame, monocle_result& result,
                         double& /*foreign_cpu_ms*/) noexcept override {
    return guarded("process", [&] { return plugin_->api().process(handle_, &frame, &result); });
  }

  monocle_status deliver(const monocle_message& message) noexcept override {
    return guarded("on_message", [&] { return plugin_->api().on_message(handle_, &message); });
  }

  [[nodiscard]] bool listens() const noexcept override {
    return plugin_->api().on_message != nullptr;
  }

  [[nodiscard]] std::string last_error() const noexcept override {
    try {
      if (!escaped_.empty()) return escaped_;
      const char* text = plugin_->api().last_error(handle_);
      return (text != nullptr && *text != '\0') ? std::string(text)
                                                : std::string("(no error text)");
    } catch (...) {
      return "(last_error() threw)";
    }
  }

 private:
  // A C++ exception escaping the C ABI is the plugin's bug (the SDK catches
  // them): the call failed, and its text is the exception's, not whatever
  // last_error() held from before.
  template <class Call>
  monocle_status guarded(const char* name, const Call& call) noexcept {
    try {
      escaped_.clear();
      return call();
    } catch (const std::exception& error) {
      note_escape(name, error.what());
    } catch (...) {
      note_escape(name, "not a std::exception");
    }
    return MONOCLE_ERROR;
  }
  void note_escape(const char* name, const char* what) noexcept {
    try {
      escaped_ = exception_across_abi(name, what);
    } catch (...) {
      escaped_.clear();
    }
  }

  std::shared_ptr<const PluginLibrary> plugin_;  // keeps the code loaded
  std::string escaped_;              // [agent strand] the last call's escaped exception, if any
  monocle_agent* handle_ = nullptr;  // owned through plugin_->api().destroy
};

}  // namespace

std::unique_ptr<AgentBackend> make_in_process_backend(std::shared_ptr<const PluginLibrary> plugin,
                                                      const monocle_host& host,
                                                      std::span<const monocle_param_value> params,
                                                      const std::string& id) {
  return std::make_unique<InProcessBackend>(std::move(plugin), host, params, id);
}

}  // namespace monocle
