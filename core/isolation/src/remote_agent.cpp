#include "monocle/isolation/remote_agent.hpp"

#include "monocle/isolation/wire.hpp"

#include <poll.h>

#include <algorithm>
#include <stdexcept>

namespace monocle {
namespace {

using Clock = std::chrono::steady_clock;

// While a call runs, the runner's memory is looked at this often; a reply
// ends the wait at once, so a quick call never waits for the poll.
constexpr std::chrono::milliseconds kPollSlice{50};
constexpr uint64_t kMiB = uint64_t{1024} * 1024;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// A flag, then the text (always on the wire, empty when the flag is 0).
std::string optional_text(wire::WireReader& reader) {
  const bool present = reader.pod<uint8_t>() != 0;
  std::string text = reader.text();
  return present ? text : std::string();
}

}  // namespace

RemoteAgent::RemoteAgent(const RemoteAgentOptions& options,
                         std::span<const monocle_param_value> params, int64_t epoch_ns,
                         RemoteHostServices& services)
    : options_(options),
      services_(services),
      process_(options.runner, options.plugin, options.agent_id, options.opencv_threads) {
  const std::string plugin = options_.plugin.string();
  // ready: the runner loaded the plugin (or says why not).
  {
    pollfd wait{process_.socket(), POLLIN, 0};
    const int ready = ::poll(&wait, 1, static_cast<int>(options_.start_deadline.count()));
    if (ready <= 0) {
      throw std::runtime_error("agent runner for " + plugin + " did not start within " +
                               std::to_string(options_.start_deadline.count()) + " ms (" +
                               process_.kill_and_reap() + ")");
    }
    const wire::Received received = wire::receive_message(process_.socket());
    if (received.bytes.empty()) {
      throw std::runtime_error("agent runner for " + plugin + " " + process_.kill_and_reap() +
                               " before it was ready (is " + options_.runner.string() + " built?)");
    }
    wire::WireReader reader(received.bytes.data(), received.bytes.size());
    if (reader.op() != wire::Op::ready) throw wire::WireError("expected ready");
    const auto version = reader.pod<uint32_t>();
    const bool ok = reader.pod<uint8_t>() != 0;
    abi_version_ = reader.pod<uint32_t>();
    listens_ = reader.pod<uint8_t>() != 0;
    const std::string error = reader.text();
    if (version != wire::kWireVersion) {
      throw std::runtime_error("agent runner " + options_.runner.string() + " speaks channel " +
                               std::to_string(version) + ", this host " +
                               std::to_string(wire::kWireVersion) + "; rebuild both together");
    }
    if (!ok) throw std::runtime_error("agent runner cannot load " + plugin + ": " + error);
  }
  wire::WireWriter request(wire::Op::create);
  request.pod(epoch_ns).pod(static_cast<uint32_t>(params.size()));
  for (const monocle_param_value& param : params) {
    request.text(param.key).pod(param.type).pod(param.number);
    request.pod(static_cast<uint8_t>(param.text != nullptr ? 1 : 0));
    request.text(param.text != nullptr ? param.text : "");
  }
  const RemoteCall created =
      call(request.finish(), nullptr, "create", options_.start_deadline, nullptr, nullptr);
  if (created.status != MONOCLE_OK) {
    throw std::runtime_error(
        "agent '" + options_.agent_id + "' (" + plugin +
        "): create() in its runner failed with status " + std::to_string(created.status) +
        (created.error.empty() ? "" : ": " + created.error) + "; see the agent's log lines above");
  }
}

RemoteAgent::~RemoteAgent() {
  if (!lost_) {
    try {
      wire::WireWriter destroy(wire::Op::destroy);
      (void)wire::send_message(process_.socket(), destroy.finish(), -1, false);
    } catch (...) {
    }
  }
  // process_'s destructor closes the socket, waits for the exit and reaps.
}

RemoteCall RemoteAgent::lose(std::string why) noexcept {
  RemoteCall outcome;
  outcome.lost = true;
  outcome.status = MONOCLE_ERROR;
  lost_ = true;
  try {
    outcome.error = std::move(why);
  } catch (...) {
  }
  return outcome;
}

RemoteCall RemoteAgent::call(const std::vector<char>& request, const FrameLease* frame,
                             const char* name, std::chrono::milliseconds deadline,
                             float* confidence, monocle_result* result) noexcept {
  if (lost_) return lose("the agent's runner is gone");
  try {
    const Clock::time_point start = Clock::now();
    // The slot's descriptor goes along the first time this runner sees
    // that slot (or its new, larger generation); afterwards it is mapped.
    int attach = -1;
    if (frame != nullptr) {
      const FrameWire& wire = frame->wire();
      const auto sent = sent_generations_.find(wire.slot);
      if (sent == sent_generations_.end() || sent->second != wire.generation) {
        attach = frame->read_fd();
      }
    }
    const wire::SendResult sent = wire::send_message(process_.socket(), request, attach, false);
    if (sent == wire::SendResult::would_block) {
      const std::string ended = process_.kill_and_reap();
      return lose(std::string("hang: the runner reads no more requests (stuck in on_message?) "
                              "before ") +
                  name + "(); runner stopped (" + ended + ")");
    }
    if (sent != wire::SendResult::sent) {
      return lose(std::string("crash: runner ") + process_.kill_and_reap() + " before " + name +
                  "()");
    }
    if (attach >= 0) sent_generations_[frame->wire().slot] = frame->wire().generation;
    const Clock::time_point until = start + deadline;
    ++calls_;
    for (;;) {
      const Clock::duration left = until - Clock::now();
      if (left <= Clock::duration::zero()) {
        const std::string ended = process_.kill_and_reap();
        return lose(std::string("hang: no answer from ") + name + "() within " +
                    std::to_string(deadline.count()) + " ms; runner stopped (" + ended + ")");
      }
      const auto slice = std::min<Clock::duration>(left, kPollSlice);
      pollfd wait{process_.socket(), POLLIN, 0};
      const int ready = ::poll(
          &wait, 1, static_cast<int>(std::chrono::ceil<std::chrono::milliseconds>(slice).count()));
      if (ready == 0 || (ready < 0 && errno == EINTR)) {
        if (options_.memory_limit_bytes > 0) {
          const uint64_t resident = process_.resident_bytes();
          if (resident > options_.memory_limit_bytes) {
            const std::string ended = process_.kill_and_reap();
            return lose(std::string("memory: resident ") + std::to_string(resident / kMiB) +
                        " MiB in " + name + "(), over memory_limit_mb " +
                        std::to_string(options_.memory_limit_bytes / kMiB) + "; runner stopped (" +
                        ended + ")");
          }
        }
        continue;
      }
      const wire::Received received = wire::receive_message(process_.socket());
      if (received.bytes.empty()) {
        return lose(std::string("crash: runner ") + process_.kill_and_reap() + " in " + name +
                    "()");
      }
      wire::WireReader reader(received.bytes.data(), received.bytes.size());
      switch (reader.op()) {
        case wire::Op::log: {
          const auto level = reader.pod<int32_t>();
          const std::string text = reader.text();
          services_.log(level, text.c_str());
          continue;
        }
        case wire::Op::post: {
          const std::string receiver = optional_text(reader);
          const auto performative = reader.pod<int32_t>();
          const std::string concept_name = reader.text();
          const std::string content = optional_text(reader);
          monocle_message message{};
          message.struct_size = sizeof(message);
          message.receiver = receiver.empty() ? nullptr : receiver.c_str();
          message.performative = performative;
          message.concept_name = concept_name.c_str();
          message.content = content.c_str();
          message.value = reader.pod<double>();
          message.frame = reader.pod<uint64_t>();
          services_.post(message);
          continue;
        }
        case wire::Op::reply:
          break;
        default:
          throw wire::WireError("unexpected message " +
                                std::to_string(static_cast<uint32_t>(reader.op())));
      }
      RemoteCall outcome;
      outcome.status = reader.pod<int32_t>();
      outcome.remote_cpu_ms = reader.pod<double>();
      const auto reported_confidence = reader.pod<float>();
      if (confidence != nullptr) *confidence = reported_confidence;
      if (reader.pod<uint8_t>() != 0) {
        const auto reported = reader.pod<monocle_result>();
        if (result != nullptr) {
          const uint32_t size = result->struct_size;
          *result = reported;
          result->struct_size = size;
        }
      }
      outcome.error = reader.text();
      outcome.wall_ms = ms_since(start);
      // A call that ends quickly is never caught by the poll above: look at
      // the memory every few calls too (reading statm costs microseconds).
      if (options_.memory_limit_bytes > 0 && calls_ % 8 == 0) {
        const uint64_t resident = process_.resident_bytes();
        if (resident > options_.memory_limit_bytes) {
          const std::string ended = process_.kill_and_reap();
          return lose(std::string("memory: resident ") + std::to_string(resident / kMiB) +
                      " MiB after " + name + "(), over memory_limit_mb " +
                      std::to_string(options_.memory_limit_bytes / kMiB) + "; runner stopped (" +
                      ended + ")");
        }
      }
      return outcome;
    }
  } catch (const std::exception& error) {
    const std::string ended = process_.kill_and_reap();
    return lose(std::string("channel: ") + error.what() + " in " + name + "(); runner stopped (" +
                ended + ")");
  } catch (...) {
    return lose("channel failure");
  }
}

RemoteCall RemoteAgent::evaluate_confidence(const FrameLease& frame, float& confidence,
                                            std::chrono::milliseconds deadline) noexcept {
  confidence = 0.0F;
  try {
    wire::WireWriter request(wire::Op::evaluate);
    request.pod(frame.wire());
    return call(request.finish(), &frame, "evaluate_confidence", deadline, &confidence, nullptr);
  } catch (...) {
    return lose("cannot send evaluate_confidence()");
  }
}

RemoteCall RemoteAgent::process(const FrameLease& frame, monocle_result& result,
                                std::chrono::milliseconds deadline) noexcept {
  try {
    wire::WireWriter request(wire::Op::process);
    request.pod(frame.wire()).pod(result.struct_size);
    return call(request.finish(), &frame, "process", deadline, nullptr, &result);
  } catch (...) {
    return lose("cannot send process()");
  }
}

bool RemoteAgent::deliver(const monocle_message& message) noexcept {
  if (lost_) return false;
  try {
    wire::WireWriter request(wire::Op::message);
    request.text(message.sender != nullptr ? message.sender : "");
    request.pod(static_cast<uint8_t>(message.receiver != nullptr ? 1 : 0));
    request.text(message.receiver != nullptr ? message.receiver : "");
    request.pod(message.performative);
    request.text(message.concept_name != nullptr ? message.concept_name : "");
    request.pod(static_cast<uint8_t>(message.content != nullptr ? 1 : 0));
    request.text(message.content != nullptr ? message.content : "");
    request.pod(message.value).pod(message.frame);
    // Never waits: a runner whose buffer is full is stuck, and the next
    // call's send says so; the message is dropped.
    return wire::send_message(process_.socket(), request.finish(), -1, false) ==
           wire::SendResult::sent;
  } catch (...) {
    return false;
  }
}

}  // namespace monocle
