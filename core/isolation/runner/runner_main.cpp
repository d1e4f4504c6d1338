// monocle-agent-runner: one agent plugin in a process of its own.
//
//   monocle-agent-runner --plugin FILE --agent ID --parent PID [--opencv-threads N]
//                                                                  (socket on fd 3)
//
// Started by the host (isolation/runner_process.cpp), never by hand. It loads
// the plugin through the host's own loader (PluginLibrary: the same ABI
// negotiation and checks), then serves the host's calls over the channel of
// isolation/wire.hpp on fd 3, one at a time, on its main thread, until the
// host sends destroy or closes its end. Frames arrive as slots of shared
// memory mapped read-only (shared_frames.hpp). The plugin's host-service
// calls (log, post_message) are sent back to the host; now_ns is answered
// here from the same monotonic clock, against the host's epoch. OpenCV's
// thread count is process-wide: the runner sets it as the host sets its own
// (host.opencv_threads, passed as --opencv-threads; 0 or absent: OpenCV's
// default), so an agent's calls cost the same in and out of process.
//
// Before loading anything it drops what it cheaply can: it dies with the host
// (PR_SET_PDEATHSIG), gains no privileges through exec (PR_SET_NO_NEW_PRIVS),
// closes every inherited descriptor but 0-3, and points stdout at stderr so
// a plugin's printf cannot mix into `--out -`. Exit codes: 0 after destroy or
// end of input, 2 bad arguments, 3 the host is already gone, 4 channel error.
#include "monocle/base/cpu_clock.hpp"
#include "monocle/base/opencv_threads.hpp"
#include "monocle/base/printable_text.hpp"
#include "monocle/isolation/shared_frames.hpp"
#include "monocle/isolation/wire.hpp"
#include "monocle/plugin/abi_struct.hpp"
#include "monocle/plugin/plugin_library.hpp"

#include <monocle/agent_abi.h>

#include <spdlog/spdlog.h>

#include <sys/prctl.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace {

using monocle::UniqueFd;
namespace wire = monocle::wire;

constexpr int kSocket = 3;

struct Arguments {
  std::string plugin;
  std::string agent;
  long parent = 0;
  int opencv_threads = 0;  // 0: OpenCV's default
};

std::optional<Arguments> parse_arguments(int argc, char** argv) {
  Arguments arguments;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string_view key = argv[i];
    if (key == "--plugin") {
      arguments.plugin = argv[i + 1];
    } else if (key == "--agent") {
      arguments.agent = argv[i + 1];
    } else if (key == "--parent") {
      arguments.parent = std::strtol(argv[i + 1], nullptr, 10);
    } else if (key == "--opencv-threads") {
      char* end = nullptr;
      const long threads = std::strtol(argv[i + 1], &end, 10);
      if (end == argv[i + 1] || *end != '\0' || threads < 0 || threads > 1024) return std::nullopt;
      arguments.opencv_threads = static_cast<int>(threads);
    } else {
      return std::nullopt;
    }
  }
  if (arguments.plugin.empty() || arguments.agent.empty() || arguments.parent <= 0) {
    return std::nullopt;
  }
  return arguments;
}

// Everything the plugin's host-service calls need. Sends are serialised: a
// plugin may log from a thread of its own while its call replies.
struct Channel {
  std::mutex send_mutex;
  int64_t epoch_ns = 0;

  void send(const std::vector<char>& message, int fd = -1) {
    const std::lock_guard lock(send_mutex);
    if (wire::send_message(kSocket, message, fd) != wire::SendResult::sent) {
      std::_Exit(4);  // the host is gone
    }
  }
};

Channel& channel() {
  static Channel instance;
  return instance;
}

void host_log(const monocle_host* /*self*/, int32_t level, const char* message) {
  try {
    if (message == nullptr) return;
    // Cut and escaped here already: a 1 MB line would not fit the channel.
    wire::WireWriter writer(wire::Op::log);
    writer.pod(level).text(monocle::printable_text(message));
    channel().send(writer.finish());
  } catch (...) {
  }
}

// Checked as the host checks it (agent_instance.cpp), so the plugin gets the
// same answer; the host checks again on arrival.
monocle_status host_post(const monocle_host* /*self*/, const monocle_message* message) {
  try {
    if (message == nullptr) return MONOCLE_ERROR_INVALID_ARGUMENT;
    if (monocle::declared_struct_size(message) < MONOCLE_MESSAGE_SIZE_V1) {
      return MONOCLE_ERROR_INVALID_ARGUMENT;
    }
    const auto known = monocle::copy_known_members<monocle_message>(message);
    if (known.concept_name == nullptr) return MONOCLE_ERROR_INVALID_ARGUMENT;
    if (known.performative < MONOCLE_INFORM || known.performative > MONOCLE_FAILURE) {
      return MONOCLE_ERROR_INVALID_ARGUMENT;
    }
    wire::WireWriter writer(wire::Op::post);
    writer.pod(static_cast<uint8_t>(known.receiver != nullptr ? 1 : 0))
        .text(known.receiver != nullptr ? known.receiver : "")
        .pod(known.performative)
        .text(known.concept_name)
        .pod(static_cast<uint8_t>(known.content != nullptr ? 1 : 0))
        .text(known.content != nullptr ? monocle::printable_text(known.content) : "")
        .pod(known.value)
        .pod(known.frame);
    channel().send(writer.finish());
    return MONOCLE_OK;
  } catch (...) {
    return MONOCLE_ERROR;
  }
}

int64_t host_now_ns(const monocle_host* /*self*/) {
  // steady_clock is CLOCK_MONOTONIC, one clock for every process of the machine.
  const auto now = std::chrono::steady_clock::now().time_since_epoch();
  return std::chrono::duration_cast<std::chrono::nanoseconds>(now).count() - channel().epoch_ns;
}

void reply(monocle_status status, double cpu_ms, float confidence, const monocle_result* result,
           const std::string& error) {
  wire::WireWriter writer(wire::Op::reply);
  writer.pod(status).pod(cpu_ms).pod(confidence);
  writer.pod(static_cast<uint8_t>(result != nullptr ? 1 : 0));
  if (result != nullptr) writer.pod(*result);
  writer.text(error);
  channel().send(writer.finish());
}

void send_ready(bool ok, uint32_t abi, bool listens, const std::string& error) {
  wire::WireWriter writer(wire::Op::ready);
  writer.pod(wire::kWireVersion).pod(static_cast<uint8_t>(ok ? 1 : 0)).pod(abi);
  writer.pod(static_cast<uint8_t>(listens ? 1 : 0)).text(error);
  channel().send(writer.finish());
}

// The one agent this runner serves.
class Served {
 public:
  explicit Served(std::shared_ptr<const monocle::PluginLibrary> plugin)
      : plugin_(std::move(plugin)) {
    // The host's table as this build knows it; a service it cannot serve
    // from here (a later revision's) stays NULL, which the ABI allows.
    host_.struct_size = sizeof(host_);
    host_.abi_version = plugin_->schema().abi_version;
    host_.host_data = nullptr;
    host_.log = &host_log;
    host_.post_message = &host_post;
    host_.now_ns = &host_now_ns;
  }
  Served(const Served&) = delete;
  Served& operator=(const Served&) = delete;
  Served(Served&&) = delete;
  Served& operator=(Served&&) = delete;
  ~Served() { destroy(); }

  void destroy() noexcept {
    if (handle_ == nullptr) return;
    try {
      plugin_->api().destroy(handle_);
    } catch (...) {
    }
    handle_ = nullptr;
  }

  void create(wire::WireReader& request) {
    channel().epoch_ns = request.pod<int64_t>();
    const auto count = request.pod<uint32_t>();
    std::vector<std::string> keys(count);
    std::vector<std::string> texts(count);
    std::vector<monocle_param_value> values(count);
    for (uint32_t i = 0; i < count; ++i) {
      keys[i] = request.text();
      values[i].type = request.pod<int32_t>();
      values[i].number = request.pod<double>();
      const bool has_text = request.pod<uint8_t>() != 0;
      texts[i] = request.text();
      values[i].key = keys[i].c_str();
      values[i].text = has_text ? texts[i].c_str() : nullptr;
    }
    monocle_status status = MONOCLE_ERROR;
    if (handle_ != nullptr) {
      status = MONOCLE_ERROR;  // one create per runner
    } else {
      try {
        status = plugin_->api().create(&host_, values.data(), count, &handle_);
      } catch (...) {
        status = MONOCLE_ERROR;
      }
      if (status != MONOCLE_OK) handle_ = nullptr;
      if (status == MONOCLE_OK && handle_ == nullptr) status = MONOCLE_ERROR;
    }
    reply(status, 0.0, 0.0F, nullptr, "");
  }

  void evaluate(wire::WireReader& request, UniqueFd fd) {
    const auto frame_wire = request.pod<monocle::FrameWire>();
    const monocle_frame frame = slots_.frame_of(frame_wire, std::move(fd));
    float confidence = 0.0F;
    const monocle::ThreadCpuStopwatch watch;
    monocle_status status = MONOCLE_ERROR;
    escaped_.clear();
    try {
      if (handle_ != nullptr) {
        status = plugin_->api().evaluate_confidence(handle_, &frame, &confidence);
      }
    } catch (const std::exception& error) {
      status = escaped("evaluate_confidence", error.what());
    } catch (...) {
      status = escaped("evaluate_confidence", "not a std::exception");
    }
    const double cpu_ms = watch.elapsed_ms();
    reply(status, cpu_ms, confidence, nullptr, status == MONOCLE_OK ? "" : error_text());
  }

  void process(wire::WireReader& request, UniqueFd fd) {
    const auto frame_wire = request.pod<monocle::FrameWire>();
    const auto result_size = request.pod<uint32_t>();
    const monocle_frame frame = slots_.frame_of(frame_wire, std::move(fd));
    monocle_result result;
    std::memset(&result, 0, sizeof(result));
    result.struct_size =
        std::max<uint32_t>(MONOCLE_RESULT_SIZE_V1, std::min<uint32_t>(result_size, sizeof(result)));
    const monocle::ThreadCpuStopwatch watch;
    monocle_status status = MONOCLE_ERROR;
    escaped_.clear();
    try {
      if (handle_ != nullptr) status = plugin_->api().process(handle_, &frame, &result);
    } catch (const std::exception& error) {
      status = escaped("process", error.what());
    } catch (...) {
      status = escaped("process", "not a std::exception");
    }
    const double cpu_ms = watch.elapsed_ms();
    reply(status, cpu_ms, 0.0F, &result, status == MONOCLE_OK ? "" : error_text());
  }

  void message(wire::WireReader& request) {
    const std::string sender = request.text();
    const bool has_receiver = request.pod<uint8_t>() != 0;
    const std::string receiver = request.text();
    const auto performative = request.pod<int32_t>();
    const std::string concept_name = request.text();
    const bool has_content = request.pod<uint8_t>() != 0;
    const std::string content = request.text();
    monocle_message view{};
    view.struct_size = sizeof(view);
    view.sender = sender.c_str();
    view.receiver = has_receiver ? receiver.c_str() : nullptr;
    view.performative = performative;
    view.concept_name = concept_name.c_str();
    view.content = has_content ? content.c_str() : nullptr;
    view.value = request.pod<double>();
    view.frame = request.pod<uint64_t>();
    if (handle_ == nullptr || plugin_->api().on_message == nullptr) return;
    monocle_status status = MONOCLE_ERROR;
    try {
      status = plugin_->api().on_message(handle_, &view);
    } catch (...) {
      status = MONOCLE_ERROR;
    }
    if (status != MONOCLE_OK) {
      host_log(&host_, MONOCLE_LOG_DEBUG,
               ("on_message(" + concept_name + ") returned " + std::to_string(status) + ": " +
                error_text())
                   .c_str());
    }
  }

 private:
  // As the in-process backend does: the call failed, with what was thrown.
  monocle_status escaped(const char* call, const char* what) noexcept {
    try {
      escaped_ = monocle::exception_across_abi(call, what);
    } catch (...) {
      escaped_.clear();
    }
    return MONOCLE_ERROR;
  }

  [[nodiscard]] std::string error_text() const {
    try {
      if (!escaped_.empty()) return escaped_;
      const char* text = handle_ != nullptr ? plugin_->api().last_error(handle_) : nullptr;
      return (text != nullptr && *text != '\0') ? monocle::printable_text(text)
                                                : std::string("(no error text)");
    } catch (...) {
      return "(last_error() threw)";
    }
  }

  std::shared_ptr<const monocle::PluginLibrary> plugin_;
  monocle_host host_{};
  monocle_agent* handle_ = nullptr;
  std::string escaped_;  // the last call's escaped exception, if any
  monocle::SlotMappings slots_;
};

void drop_what_we_can(long parent) {
  // Dies with the host; if the host died before this line, leave now.
  (void)::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != static_cast<pid_t>(parent)) std::_Exit(3);
  (void)::prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0);
  (void)::close_range(kSocket + 1, ~0U, 0);
  (void)::dup2(STDERR_FILENO, STDOUT_FILENO);
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<Arguments> arguments = parse_arguments(argc, argv);
  if (!arguments.has_value()) {
    std::fprintf(stderr,
                 "monocle-agent-runner: started by the monocle host only "
                 "(--plugin FILE --agent ID --parent PID [--opencv-threads N], socket on fd "
                 "3)\n");
    return 2;
  }
  drop_what_we_can(arguments->parent);
  // The loader's own log lines would go to stdout; the host logs what matters.
  spdlog::set_level(spdlog::level::off);
  // Before the plugin is loaded and creates anything: as session.cpp does in
  // the host.
  monocle::apply_opencv_threads(arguments->opencv_threads);

  std::unique_ptr<Served> served;
  try {
    auto plugin = monocle::PluginLibrary::load(arguments->plugin);
    if (plugin->schema().id != arguments->agent) {
      send_ready(
          false, 0, false,
          "declares agent '" + plugin->schema().id + "', expected '" + arguments->agent + "'");
      return 0;
    }
    const uint32_t abi = plugin->schema().abi_version;
    const bool listens = plugin->api().on_message != nullptr;
    served = std::make_unique<Served>(std::move(plugin));
    send_ready(true, abi, listens, "");
  } catch (const std::exception& error) {
    send_ready(false, 0, false, error.what());
    return 0;
  }

  try {
    for (;;) {
      wire::Received received = wire::receive_message(kSocket);
      if (received.bytes.empty()) break;  // the host closed its end
      wire::WireReader request(received.bytes.data(), received.bytes.size());
      switch (request.op()) {
        case wire::Op::create:
          served->create(request);
          break;
        case wire::Op::evaluate:
          served->evaluate(request, std::move(received.fd));
          break;
        case wire::Op::process:
          served->process(request, std::move(received.fd));
          break;
        case wire::Op::message:
          served->message(request);
          break;
        case wire::Op::destroy:
          served->destroy();
          // _Exit: the plugin's code stays mapped until the process is gone,
          // so a thread it left running cannot run unmapped code.
          std::_Exit(0);
        default:
          throw wire::WireError("unexpected request " +
                                std::to_string(static_cast<uint32_t>(request.op())));
      }
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "monocle-agent-runner (%s): %s\n", arguments->agent.c_str(), error.what());
    return 4;
  }
  served->destroy();
  std::_Exit(0);
}
