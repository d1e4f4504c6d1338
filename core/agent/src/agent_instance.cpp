#include "monocle/agent/agent_instance.hpp"

#include "agent_backend.hpp"
#include "host_link.hpp"

#include "monocle/base/cpu_clock.hpp"
#include "monocle/base/printable_text.hpp"
#include "monocle/plugin/abi_struct.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace monocle {
namespace {

// Receivers and concept names are ids, not prose.
constexpr size_t kMaxNameBytes = 128;

// A region inside the image, or none: a plugin's rectangle is cut to the
// frame (in 64 bits, so INT_MIN or a negative size cannot overflow).
void clamp_region(const monocle_frame& frame, monocle_result& result) noexcept {
  if (result.has_region == 0) return;
  const int64_t width = frame.image.data != nullptr ? frame.image.width : frame.gray.width;
  const int64_t height = frame.image.data != nullptr ? frame.image.height : frame.gray.height;
  monocle_rect& box = result.region;
  const int64_t x0 = std::clamp<int64_t>(box.x, 0, width);
  const int64_t y0 = std::clamp<int64_t>(box.y, 0, height);
  const int64_t x1 =
      std::clamp<int64_t>(int64_t{box.x} + std::max<int64_t>(box.width, 0), 0, width);
  const int64_t y1 =
      std::clamp<int64_t>(int64_t{box.y} + std::max<int64_t>(box.height, 0), 0, height);
  if (x1 <= x0 || y1 <= y0) {
    result.has_region = 0;
    box = monocle_rect{};
    return;
  }
  box = monocle_rect{static_cast<int32_t>(x0), static_cast<int32_t>(y0),
                     static_cast<int32_t>(x1 - x0), static_cast<int32_t>(y1 - y0)};
}

// Typed answers the ABI documents as metres, seconds and pixels: a NaN, or a
// negative distance, is no answer.
void drop_meaningless_answers(monocle_result& result) noexcept {
  if (result.has_distance != 0 && !(result.distance_m >= 0.0)) result.has_distance = 0;
  if (result.has_ttc != 0 && std::isnan(result.ttc_s)) result.has_ttc = 0;
  if (result.has_foe != 0 && !(std::isfinite(result.foe_x) && std::isfinite(result.foe_y))) {
    result.has_foe = 0;
  }
  if (result.free_space_count > MONOCLE_MAX_FREE_SPACE_BINS) {
    result.free_space_count = MONOCLE_MAX_FREE_SPACE_BINS;
  }
}

HostLink* link_of(const monocle_host* self) noexcept {
  return self == nullptr ? nullptr : static_cast<HostLink*>(self->host_data);
}

spdlog::level::level_enum to_spdlog(int32_t level) {
  switch (level) {
    case MONOCLE_LOG_TRACE:
      return spdlog::level::trace;
    case MONOCLE_LOG_DEBUG:
      return spdlog::level::debug;
    case MONOCLE_LOG_INFO:
      return spdlog::level::info;
    case MONOCLE_LOG_WARN:
      return spdlog::level::warn;
    default:
      return spdlog::level::err;
  }
}

}  // namespace

AgentInstance::AgentInstance(std::shared_ptr<const PluginLibrary> plugin,
                             const AgentSettings& settings, MessageSpace& messages,
                             int quarantine_after,
                             const std::optional<std::filesystem::path>& learned_state,
                             int opencv_threads)
    : plugin_(std::move(plugin)),
      id_(settings.id),
      weight_(settings.weight),
      min_period_(settings.min_period),
      max_period_(settings.max_period),
      messages_(messages),
      quarantine_after_(quarantine_after),
      isolation_(settings.isolation),
      link_(new_host_link()) {
  monocle_host& host = link_.host;
  host.struct_size = sizeof(host);
  host.abi_version = plugin_->schema().abi_version;
  host.host_data = &link_;
  host.log = &AgentInstance::host_log;
  host.post_message = &AgentInstance::host_post;
  host.now_ns = &AgentInstance::host_now_ns;
  host.state_dir = &AgentInstance::host_state_dir;
  {
    const std::unique_lock lock(link_.mutex);
    link_.agent = this;
  }
  if (learned_state.has_value() && plugin_->schema().abi_version >= 3) {
    const std::filesystem::path folder = std::filesystem::absolute(*learned_state / id_);
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error) {
      throw std::runtime_error("agent '" + id_ + "': cannot create its learned-state folder " +
                               folder.string() + ": " + error.message());
    }
    state_dir_ = folder.string();
    spdlog::debug("agent '{}': learned state in {}", id_, state_dir_);
  }

  const std::vector<monocle_param_value> values = abi_param_values(settings.params);
  if (isolation_ == IsolationKind::process) {
    const int64_t epoch_ns =
        std::chrono::duration_cast<std::chrono::nanoseconds>(epoch_.time_since_epoch()).count();
    backend_ = make_process_backend(
        plugin_, link_.host, values, settings, epoch_ns, opencv_threads,
        [this](const std::string& text, uint64_t frame) { post_restart_notice(text, frame); });
  } else {
    backend_ = make_in_process_backend(plugin_, link_.host, values, id_);
  }
  spdlog::debug("agent '{}': created from {} ({})", id_, plugin_->file().string(),
                isolation_name(isolation_));
}

AgentInstance::~AgentInstance() {
  backend_.reset();  // destroy(): the agent may still use the host services in it
  // From now on the plugin's host table answers nothing (src/host_link.hpp).
  const std::unique_lock lock(link_.mutex);
  link_.agent = nullptr;
}

uint32_t AgentInstance::reads() const noexcept {
  return plugin_->schema().reads;
}

uint64_t AgentInstance::restarts() const noexcept {
  return backend_->restarts();
}

std::string AgentInstance::plugin_error_text() const noexcept {
  try {
    return printable_text(backend_->last_error());
  } catch (...) {
    return "(no error text: out of memory)";
  }
}

void AgentInstance::post_restart_notice(const std::string& text, uint64_t frame) noexcept {
  try {
    messages_.post(Message{"host", "", MONOCLE_FAILURE, "restart", "agent '" + id_ + "': " + text,
                           static_cast<double>(backend_ ? backend_->restarts() : 0), frame});
  } catch (...) {
  }
}

CallOutcome AgentInstance::account(monocle_status status, double cpu_ms, const char* call,
                                   uint64_t frame, int& consecutive) noexcept {
  CallOutcome outcome;
  outcome.cpu_ms = cpu_ms;
  if (status == MONOCLE_OK) {
    consecutive = 0;
    outcome.ok = true;
    return outcome;
  }
  ++failures_;
  ++consecutive;
  try {
    outcome.error = std::string(call) + " failed (status " + std::to_string(status) +
                    "): " + plugin_error_text();
    spdlog::warn("agent '{}': frame {}: {}", id_, frame, outcome.error);
    const bool fatal = status == MONOCLE_ERROR_FATAL;
    if (fatal || consecutive >= quarantine_after_) {
      (void)quarantine(
          fatal ? "fatal error: " + outcome.error
                : std::to_string(consecutive) + " consecutive failures, last: " + outcome.error,
          frame);
    }
  } catch (...) {
    // Out of memory while describing a failure: the status already says enough.
  }
  return outcome;
}

CallOutcome AgentInstance::evaluate_confidence(const monocle_frame& frame,
                                               float& confidence) noexcept {
  confidence = 0.0F;
  const ThreadCpuStopwatch watch;
  double foreign_cpu_ms = 0.0;
  monocle_status status = backend_->evaluate_confidence(frame, confidence, foreign_cpu_ms);
  if (status != MONOCLE_OK || !(confidence >= 0.0F && confidence <= 1.0F)) {
    if (status == MONOCLE_OK) status = MONOCLE_ERROR_INVALID_ARGUMENT;
    confidence = 0.0F;
  }
  return account(status, watch.elapsed_ms() + foreign_cpu_ms, "evaluate_confidence", frame.sequence,
                 consecutive_evaluate_failures_);
}

CallOutcome AgentInstance::process(const monocle_frame& frame, monocle_result& result) noexcept {
  std::memset(&result, 0, sizeof(result));
  result.struct_size = sizeof(result);
  const auto started = std::chrono::steady_clock::now();
  const ThreadCpuStopwatch watch;
  double foreign_cpu_ms = 0.0;
  const monocle_status status = backend_->process(frame, result, foreign_cpu_ms);
  const double wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  if (status == MONOCLE_OK) {
    // Contain a sloppy agent: keep the result inside its documented ranges.
    if (!(result.confidence >= 0.0F && result.confidence <= 1.0F)) result.confidence = 0.0F;
    if (result.value_count > MONOCLE_MAX_VALUES) result.value_count = MONOCLE_MAX_VALUES;
    for (uint32_t i = 0; i < result.value_count; ++i) {
      result.values[i].name[MONOCLE_VALUE_NAME_SIZE - 1] = '\0';
    }
    clamp_region(frame, result);
    drop_meaningless_answers(result);
  }
  CallOutcome outcome = account(status, watch.elapsed_ms() + foreign_cpu_ms, "process",
                                frame.sequence, consecutive_process_failures_);
  outcome.wall_ms = wall_ms;
  return outcome;
}

std::string AgentInstance::quarantine_reason() const {
  const std::lock_guard lock(quarantine_mutex_);
  return quarantine_reason_;
}

bool AgentInstance::quarantine(const std::string& reason, uint64_t frame) noexcept {
  try {
    {
      const std::lock_guard lock(quarantine_mutex_);
      if (quarantined_) return false;
      quarantine_reason_ = reason;
      quarantined_ = true;
    }
    spdlog::error("agent '{}': quarantined for the rest of the run ({})", id_, reason);
    messages_.post(Message{"host", "", MONOCLE_FAILURE, "quarantine", reason, 0.0, frame});
    return true;
  } catch (...) {
    quarantined_ = true;  // even without the words, stop calling it
    return true;
  }
}

void AgentInstance::deliver(const Message& message) noexcept {
  if (!backend_->listens() || quarantined_) return;
  try {
    const monocle_message view = to_abi(message);
    const monocle_status status = backend_->deliver(view);
    if (status != MONOCLE_OK) {
      spdlog::debug("agent '{}': on_message({}) returned {}: {}", id_, message.concept_name,
                    static_cast<int>(status), plugin_error_text());
    }
  } catch (...) {
    spdlog::warn("agent '{}': on_message threw; ignored", id_);
  }
}

void AgentInstance::host_log(const monocle_host* self, int32_t level, const char* message) {
  // The logger never throws into its caller, least of all across the ABI.
  try {
    HostLink* link = link_of(self);
    if (link == nullptr || message == nullptr) return;
    const std::shared_lock lock(link->mutex);
    if (link->agent == nullptr) return;  // after destroy(): refused
    // Escaped and cut (base/printable_text.hpp): a plugin cannot forge the
    // host's own log lines or drive the terminal.
    spdlog::log(to_spdlog(level), "[{}] {}", link->agent->id_, printable_text(message));
  } catch (...) {
  }
}

monocle_status AgentInstance::host_post(const monocle_host* self, const monocle_message* message) {
  try {
    HostLink* link = link_of(self);
    if (link == nullptr || message == nullptr) return MONOCLE_ERROR_INVALID_ARGUMENT;
    // The message grows at its end: read only what the plugin's struct_size
    // covers (members its revision lacks read as zero / NULL).
    if (declared_struct_size(message) < MONOCLE_MESSAGE_SIZE_V1) {
      return MONOCLE_ERROR_INVALID_ARGUMENT;
    }
    const auto known = copy_known_members<monocle_message>(message);
    if (known.concept_name == nullptr) return MONOCLE_ERROR_INVALID_ARGUMENT;
    if (known.performative < MONOCLE_INFORM || known.performative > MONOCLE_FAILURE) {
      return MONOCLE_ERROR_INVALID_ARGUMENT;
    }
    const std::shared_lock lock(link->mutex);
    AgentInstance* agent = link->agent;
    if (agent == nullptr) return MONOCLE_ERROR;  // after destroy(): refused
    agent->messages_.post(Message{
        agent->id_, known.receiver != nullptr ? printable_text(known.receiver, kMaxNameBytes) : "",
        static_cast<monocle_performative>(known.performative),
        printable_text(known.concept_name, kMaxNameBytes),
        known.content != nullptr ? printable_text(known.content) : "", known.value, known.frame});
    return MONOCLE_OK;
  } catch (...) {
    return MONOCLE_ERROR;
  }
}

const char* AgentInstance::host_state_dir(const monocle_host* self) {
  try {
    HostLink* link = link_of(self);
    if (link == nullptr) return nullptr;
    const std::shared_lock lock(link->mutex);
    // The text lives as long as the agent, and so as long as it may be used.
    const AgentInstance* agent = link->agent;
    if (agent == nullptr || agent->state_dir_.empty()) return nullptr;
    return agent->state_dir_.c_str();
  } catch (...) {
    return nullptr;
  }
}

int64_t AgentInstance::host_now_ns(const monocle_host* self) {
  try {
    HostLink* link = link_of(self);
    if (link == nullptr) return 0;
    const std::shared_lock lock(link->mutex);
    if (link->agent == nullptr) return 0;  // after destroy(): refused
    const auto elapsed = std::chrono::steady_clock::now() - link->agent->epoch_;
    return std::chrono::duration_cast<std::chrono::nanoseconds>(elapsed).count();
  } catch (...) {
    return 0;
  }
}

}  // namespace monocle
