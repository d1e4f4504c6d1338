// monocle SDK: turn a C++ class into an agent plugin.
//
// Header-only; depends on nothing but the C ABI and the standard library, so
// a plugin built out of tree from sdk/ alone links nothing of the host.
//
//   class MyAgent final : public monocle::sdk::Agent {
//    public:
//     MyAgent(const monocle::sdk::Host& host, const monocle::sdk::Params& params);
//     float evaluate_confidence(const monocle_frame& frame) override;
//     void process(const monocle_frame& frame, monocle::sdk::Result& result) override;
//   };
//   MONOCLE_AGENT_PLUGIN(MyAgent, kMyDescriptor)
//
// Every exception thrown by the class is caught at the ABI boundary and turned
// into a status plus last_error() text: nothing unwinds into the host.
// Throw monocle::sdk::FatalError to ask the host to quarantine the agent.
//
// The host may be older than these headers (docs/abi.md, "Evolving the ABI"):
// the agent always sees full-size structs. Frames and messages are copied
// into zeroed local structs (what the host's struct_size covers, the rest
// zero; struct_size stays the host's, so MONOCLE_STRUCT_HAS tells which
// members the host sent), the result is written into a zeroed full-size local
// result of which only the host's struct_size is copied back, and Host calls
// a service only when the host's table has it.
#ifndef MONOCLE_SDK_AGENT_PLUGIN_HPP
#define MONOCLE_SDK_AGENT_PLUGIN_HPP

#include <monocle/agent_abi.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace monocle::sdk {

// Thrown by an agent that cannot continue; mapped to MONOCLE_ERROR_FATAL.
class FatalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The host services table, borrowed for the agent's lifetime.
class Host {
 public:
  explicit Host(const monocle_host* host) noexcept : host_(host) {}

  void log(monocle_log_level level, const std::string& message) const noexcept {
    if (host_ != nullptr && MONOCLE_STRUCT_HAS(host_, monocle_host, log) && host_->log != nullptr) {
      host_->log(host_, level, message.c_str());
    }
  }
  void debug(const std::string& message) const noexcept { log(MONOCLE_LOG_DEBUG, message); }
  void info(const std::string& message) const noexcept { log(MONOCLE_LOG_INFO, message); }
  void warn(const std::string& message) const noexcept { log(MONOCLE_LOG_WARN, message); }

  // Posts a message (sender is set by the host). Returns false if refused.
  bool post(monocle_performative performative, const char* concept_name, double value,
            uint64_t frame, const char* receiver = nullptr,
            const char* content = nullptr) const noexcept {
    if (host_ == nullptr || !MONOCLE_STRUCT_HAS(host_, monocle_host, post_message) ||
        host_->post_message == nullptr) {
      return false;
    }
    monocle_message message{};
    message.struct_size = sizeof(message);
    message.receiver = receiver;
    message.performative = performative;
    message.concept_name = concept_name;
    message.content = content;
    message.value = value;
    message.frame = frame;
    return host_->post_message(host_, &message) == MONOCLE_OK;
  }

  [[nodiscard]] int64_t now_ns() const noexcept {
    if (host_ == nullptr || !MONOCLE_STRUCT_HAS(host_, monocle_host, now_ns) ||
        host_->now_ns == nullptr) {
      return 0;
    }
    return host_->now_ns(host_);
  }

  // Revision 3. The folder where this agent instance may keep what it learnt
  // across runs (created by the host), or empty when the run keeps no state
  // or the host is older than revision 3.
  [[nodiscard]] std::optional<std::filesystem::path> state_dir() const {
    if (host_ == nullptr || !MONOCLE_STRUCT_HAS(host_, monocle_host, state_dir) ||
        host_->state_dir == nullptr) {
      return std::nullopt;
    }
    const char* folder = host_->state_dir(host_);
    if (folder == nullptr || *folder == '\0') return std::nullopt;
    return std::filesystem::path(folder);
  }

 private:
  const monocle_host* host_;
};

// Validated parameter values, looked up by key. The host guarantees one value
// per declared parameter, so a missing key is a programming error (throws).
class Params {
 public:
  Params(const monocle_param_value* values, uint32_t count) noexcept
      : values_(values), count_(count) {}

  [[nodiscard]] double number(std::string_view key) const { return find(key).number; }
  [[nodiscard]] int integer(std::string_view key) const {
    return static_cast<int>(std::lround(find(key).number));
  }
  [[nodiscard]] bool flag(std::string_view key) const { return find(key).number != 0.0; }
  [[nodiscard]] std::string text(std::string_view key) const {
    const char* text = find(key).text;
    return text != nullptr ? std::string(text) : std::string();
  }

 private:
  [[nodiscard]] const monocle_param_value& find(std::string_view key) const {
    for (uint32_t i = 0; i < count_; ++i) {
      if (values_[i].key != nullptr && key == values_[i].key) return values_[i];
    }
    throw std::invalid_argument("parameter '" + std::string(key) + "' was not provided");
  }

  const monocle_param_value* values_;
  uint32_t count_;
};

// Write access to the result of one process() call.
class Result {
 public:
  explicit Result(monocle_result& result) noexcept : result_(result) {}

  void set_obstacle(bool obstacle) noexcept { result_.obstacle = obstacle ? 1 : 0; }
  void set_confidence(float confidence) noexcept {
    result_.confidence = std::isfinite(confidence) ? std::clamp(confidence, 0.0F, 1.0F) : 0.0F;
  }
  void set_ttc(double seconds) noexcept {
    result_.has_ttc = std::isnan(seconds) ? 0 : 1;
    result_.ttc_s = seconds;
  }
  void set_region(int x, int y, int width, int height) noexcept {
    result_.has_region = 1;
    result_.region = monocle_rect{x, y, width, height};
  }
  // Revision 2. Distance along the floor to the nearest obstacle on the path;
  // a negative or NaN distance is no answer.
  void set_distance(double metres) noexcept {
    result_.has_distance = (metres >= 0.0) ? 1 : 0;  // NaN fails the comparison
    result_.distance_m = result_.has_distance != 0 ? metres : 0.0;
  }
  // Revision 2. The focus of expansion, frame pixels.
  void set_focus_of_expansion(float x, float y) noexcept {
    result_.has_foe = (std::isfinite(x) && std::isfinite(y)) ? 1 : 0;
    result_.foe_x = x;
    result_.foe_y = y;
  }
  // Revision 2. The free distance per column bin, left to right (INFINITY:
  // free as far as seen); bins past MONOCLE_MAX_FREE_SPACE_BINS are dropped.
  void set_free_space(const float* metres, size_t bins) noexcept {
    const size_t count = std::min<size_t>(bins, MONOCLE_MAX_FREE_SPACE_BINS);
    for (size_t i = 0; i < count; ++i) result_.free_space_m[i] = metres[i];
    result_.free_space_count = static_cast<uint32_t>(count);
  }
  // Adds a diagnostic number; silently dropped past MONOCLE_MAX_VALUES.
  void add_value(const char* name, double value) noexcept {
    if (result_.value_count >= MONOCLE_MAX_VALUES) return;
    monocle_named_value& slot = result_.values[result_.value_count++];
    std::snprintf(slot.name, sizeof(slot.name), "%s", name);
    slot.value = value;
  }
  // The whole result as these headers describe it, for members without a
  // setter. Members past raw().struct_size (the host's) never reach the host.
  [[nodiscard]] monocle_result& raw() noexcept { return result_; }
  [[nodiscard]] const monocle_result& raw() const noexcept { return result_; }

 private:
  monocle_result& result_;
};

// What a revision-2 host hands with the frame. The Adapter gives the agent a
// full-size frame, so from an older host these read as absent.
[[nodiscard]] inline const monocle_camera* camera_of(const monocle_frame& frame) noexcept {
  return frame.camera;
}
[[nodiscard]] inline const monocle_danger* danger_of(const monocle_frame& frame) noexcept {
  return frame.danger;
}
// The forward speed in m/s, or a negative value when unknown.
[[nodiscard]] inline double speed_of(const monocle_frame& frame) noexcept {
  return frame.speed_known != 0 ? frame.speed_mps : -1.0;
}

// Base class of a C++ agent. One instance is never called from two threads at
// once (the host's promise), so members need no locking.
class Agent {
 public:
  Agent() = default;
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;
  Agent(Agent&&) = delete;
  Agent& operator=(Agent&&) = delete;
  virtual ~Agent() = default;

  // Cheap: how well does this scene suit the agent, 0..1.
  virtual float evaluate_confidence(const monocle_frame& frame) = 0;
  // Expensive: the full estimation.
  virtual void process(const monocle_frame& frame, Result& result) = 0;
  // Optional: a message from another agent or the host.
  virtual void on_message(const monocle_message& /*message*/) {}
};

// Convenience constructors for parameter declarations.
constexpr monocle_param_decl double_param(const char* key, double default_value, double min,
                                          double max, const char* unit, const char* help) {
  return monocle_param_decl{
      key, MONOCLE_PARAM_DOUBLE, default_value, min, max, nullptr, nullptr, unit, help};
}
constexpr monocle_param_decl int_param(const char* key, int default_value, int min, int max,
                                       const char* unit, const char* help) {
  return monocle_param_decl{key,
                            MONOCLE_PARAM_INT,
                            static_cast<double>(default_value),
                            static_cast<double>(min),
                            static_cast<double>(max),
                            nullptr,
                            nullptr,
                            unit,
                            help};
}
constexpr monocle_param_decl bool_param(const char* key, bool default_value, const char* help) {
  return monocle_param_decl{
      key, MONOCLE_PARAM_BOOL, default_value ? 1.0 : 0.0, 0.0, 1.0, nullptr, nullptr, nullptr,
      help};
}
constexpr monocle_param_decl choice_param(const char* key, const char* default_value,
                                          const char* const* choices, const char* help) {
  return monocle_param_decl{
      key, MONOCLE_PARAM_CHOICE, 0.0, 0.0, 0.0, default_value, choices, nullptr, help};
}

namespace detail {

// The C handle behind monocle_agent*: owns the C++ agent and its error text.
struct Instance {
  std::unique_ptr<Agent> agent;
  std::string last_error;
};

inline Instance* instance_of(monocle_agent* handle) noexcept {
  return reinterpret_cast<Instance*>(handle);
}
inline const Instance* instance_of(const monocle_agent* handle) noexcept {
  return reinterpret_cast<const Instance*>(handle);
}

// Copies the members of a growable ABI struct the host filled that its
// struct_size covers into `copy`, zeroing the rest; struct_size stays the
// host's. False (with the reason in `error`) below the revision-1 size.
template <typename Struct>
bool copy_known(const Struct* source, std::size_t revision_one_size, const char* what, Struct& copy,
                std::string& error) noexcept {
  uint32_t size = 0;
  std::memcpy(&size, source, sizeof(size));
  std::memset(&copy, 0, sizeof(copy));
  if (size < revision_one_size) {
    try {
      error = std::string(what) + " struct_size " + std::to_string(size) +
              " is smaller than revision 1's " + std::to_string(revision_one_size) + " bytes";
    } catch (...) {
    }
    return false;
  }
  std::memcpy(&copy, source, std::min<std::size_t>(size, sizeof(copy)));
  return true;
}

// Runs `body` and maps every exception to a status, recording its text.
template <typename Body>
monocle_status guarded(Instance& instance, Body&& body) noexcept {
  try {
    instance.last_error.clear();
    std::forward<Body>(body)();
    return MONOCLE_OK;
  } catch (const FatalError& error) {
    instance.last_error = error.what();
    return MONOCLE_ERROR_FATAL;
  } catch (const std::exception& error) {
    instance.last_error = error.what();
    return MONOCLE_ERROR;
  } catch (...) {
    instance.last_error = "unknown exception";
    return MONOCLE_ERROR;
  }
}

template <typename AgentClass>
struct Adapter {
  static monocle_status create(const monocle_host* host, const monocle_param_value* params,
                               uint32_t param_count, monocle_agent** out) noexcept {
    if (out == nullptr) return MONOCLE_ERROR_INVALID_ARGUMENT;
    *out = nullptr;
    const Host host_ref(host);
    try {
      auto instance = std::make_unique<Instance>();
      instance->agent = std::make_unique<AgentClass>(host_ref, Params(params, param_count));
      *out = reinterpret_cast<monocle_agent*>(instance.release());
      return MONOCLE_OK;
    } catch (const std::exception& error) {
      host_ref.log(MONOCLE_LOG_ERROR, std::string("create failed: ") + error.what());
    } catch (...) {
      host_ref.log(MONOCLE_LOG_ERROR, "create failed: unknown exception");
    }
    return MONOCLE_ERROR;
  }

  static void destroy(monocle_agent* self) noexcept {
    // Reclaims ownership taken in create(); destructors must not throw.
    std::unique_ptr<Instance> owned(instance_of(self));
  }

  static monocle_status evaluate_confidence(monocle_agent* self, const monocle_frame* frame,
                                            float* confidence) noexcept {
    if (self == nullptr || frame == nullptr || confidence == nullptr) {
      return MONOCLE_ERROR_INVALID_ARGUMENT;
    }
    Instance& instance = *instance_of(self);
    monocle_frame known;
    if (!copy_known(frame, MONOCLE_FRAME_SIZE_V1, "frame", known, instance.last_error)) {
      return MONOCLE_ERROR_INVALID_ARGUMENT;
    }
    return guarded(instance, [&] {
      const float value = instance.agent->evaluate_confidence(known);
      *confidence = std::isfinite(value) ? std::clamp(value, 0.0F, 1.0F) : 0.0F;
    });
  }

  static monocle_status process(monocle_agent* self, const monocle_frame* frame,
                                monocle_result* result) noexcept {
    if (self == nullptr || frame == nullptr || result == nullptr) {
      return MONOCLE_ERROR_INVALID_ARGUMENT;
    }
    Instance& instance = *instance_of(self);
    monocle_frame known;
    if (!copy_known(frame, MONOCLE_FRAME_SIZE_V1, "frame", known, instance.last_error)) {
      return MONOCLE_ERROR_INVALID_ARGUMENT;
    }
    // The agent writes a full-size result; the host gets back only what its
    // struct_size covers, with its struct_size unchanged.
    monocle_result local;
    if (!copy_known(result, MONOCLE_RESULT_SIZE_V1, "result", local, instance.last_error)) {
      return MONOCLE_ERROR_INVALID_ARGUMENT;
    }
    const uint32_t host_size = local.struct_size;
    const monocle_status status = guarded(instance, [&] {
      Result writer(local);
      instance.agent->process(known, writer);
    });
    local.struct_size = host_size;
    std::memcpy(result, &local, std::min<std::size_t>(host_size, sizeof(local)));
    return status;
  }

  static monocle_status on_message(monocle_agent* self, const monocle_message* message) noexcept {
    if (self == nullptr || message == nullptr) return MONOCLE_ERROR_INVALID_ARGUMENT;
    Instance& instance = *instance_of(self);
    monocle_message known;
    if (!copy_known(message, MONOCLE_MESSAGE_SIZE_V1, "message", known, instance.last_error)) {
      return MONOCLE_ERROR_INVALID_ARGUMENT;
    }
    return guarded(instance, [&] { instance.agent->on_message(known); });
  }

  static const char* last_error(const monocle_agent* self) noexcept {
    return self == nullptr ? "" : instance_of(self)->last_error.c_str();
  }

  static const monocle_agent_api* table(const monocle_agent_descriptor* descriptor) noexcept {
    // Filled member by member, so a member a later revision adds is zero
    // (and -Wmissing-field-initializers has nothing to say).
    static const monocle_agent_api api = [descriptor] {
      monocle_agent_api table{};
      table.struct_size = sizeof(monocle_agent_api);
      table.abi_version = MONOCLE_ABI_VERSION;
      table.descriptor = descriptor;
      table.create = &create;
      table.destroy = &destroy;
      table.evaluate_confidence = &evaluate_confidence;
      table.process = &process;
      table.on_message = &on_message;
      table.last_error = &last_error;
      return table;
    }();
    return &api;
  }
};

inline monocle_status negotiate(uint32_t host_min_abi, uint32_t host_max_abi,
                                const monocle_agent_api* api,
                                const monocle_agent_api** out_api) noexcept {
  if (out_api == nullptr) return MONOCLE_ERROR_INVALID_ARGUMENT;
  *out_api = nullptr;
  if (MONOCLE_ABI_VERSION < host_min_abi || MONOCLE_ABI_VERSION > host_max_abi) {
    return MONOCLE_ERROR_ABI_MISMATCH;
  }
  *out_api = api;
  return MONOCLE_OK;
}

}  // namespace detail
}  // namespace monocle::sdk

// Defines the plugin's single exported entry point for `AgentClass`, described
// by `descriptor` (a monocle_agent_descriptor with static storage).
#define MONOCLE_AGENT_PLUGIN(AgentClass, descriptor)                                   \
  MONOCLE_EXTERN_C MONOCLE_EXPORT monocle_status monocle_agent_entry_v1(               \
      uint32_t host_min_abi, uint32_t host_max_abi, const monocle_agent_api** out_api) \
      MONOCLE_NOEXCEPT {                                                               \
    return ::monocle::sdk::detail::negotiate(                                          \
        host_min_abi, host_max_abi,                                                    \
        ::monocle::sdk::detail::Adapter<AgentClass>::table(&(descriptor)), out_api);   \
  }

#endif  // MONOCLE_SDK_AGENT_PLUGIN_HPP
