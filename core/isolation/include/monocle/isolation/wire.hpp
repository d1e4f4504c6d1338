// The private channel between the host and one monocle-agent-runner.
//
// Transport: an AF_UNIX SOCK_SEQPACKET socketpair. A seqpacket socket keeps
// message boundaries and is reliable and ordered, so every datagram is one
// whole message and no stream framing is needed; the datagram's length is
// its length prefix. A message is a fixed Header { op, payload size } then
// the payload, built by WireWriter and read by WireReader: little-endian
// PODs in order, strings as u32 length + bytes (never NUL-terminated on the
// wire). At most kMaxWireMessage bytes. A frame slot's file descriptor rides
// along as SCM_RIGHTS ancillary data the first time a runner needs it.
//
// Both ends are built from the same tree (the host refuses a runner whose
// kWireVersion differs), so ABI structs without pointers (monocle_result,
// monocle_camera, monocle_danger) cross as their bytes. This is not a stable
// or public protocol.
//
// The conversation, one call at a time (the host's strand guarantees it):
//   runner -> host  ready(wire version, abi revision | error text)   once, after loading
//   host -> runner  create(params) | evaluate(frame) | process(frame)
//   runner -> host  log(...) / post(...)* while the plugin runs, then reply(...)
//   host -> runner  message(...)   one-way: on_message has no reply
//   host -> runner  destroy        one-way; then the host closes its end
#ifndef MONOCLE_ISOLATION_WIRE_HPP
#define MONOCLE_ISOLATION_WIRE_HPP

#include "monocle/isolation/unique_fd.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace monocle::wire {

inline constexpr uint32_t kWireVersion = 2;  // 2: frames carry the small gray image
inline constexpr std::size_t kMaxWireMessage = std::size_t{64} * 1024;

enum class Op : uint32_t {
  // host -> runner
  create = 1,
  evaluate = 2,
  process = 3,
  message = 4,
  destroy = 5,
  // runner -> host
  ready = 16,
  reply = 17,
  log = 18,
  post = 19,
};

struct Header {
  uint32_t op = 0;
  uint32_t payload_bytes = 0;
};

class WireError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// [one thread] Builds one message.
class WireWriter {
 public:
  explicit WireWriter(Op op);
  template <typename Pod>
  WireWriter& pod(const Pod& value) {
    static_assert(std::is_trivially_copyable_v<Pod>);
    const auto* bytes = reinterpret_cast<const char*>(&value);
    bytes_.insert(bytes_.end(), bytes, bytes + sizeof(Pod));
    return *this;
  }
  WireWriter& text(std::string_view value);
  // The finished message, header filled in. Throws WireError when too long.
  [[nodiscard]] const std::vector<char>& finish();

 private:
  std::vector<char> bytes_;
};

// [one thread] Reads one received message; every read is bounds-checked and
// throws WireError on a short or malformed message.
class WireReader {
 public:
  WireReader(const char* data, std::size_t size);
  [[nodiscard]] Op op() const noexcept { return op_; }
  template <typename Pod>
  Pod pod() {
    static_assert(std::is_trivially_copyable_v<Pod>);
    Pod value{};
    std::memcpy(&value, take(sizeof(Pod)), sizeof(Pod));
    return value;
  }
  std::string text();

 private:
  const char* take(std::size_t bytes);
  const char* data_;
  std::size_t size_;
  std::size_t at_ = 0;
  Op op_ = Op::ready;
};

// A received datagram and the descriptor that came with it, if any.
struct Received {
  std::vector<char> bytes;  // empty: the peer closed its end
  UniqueFd fd;
};

enum class SendResult { sent, peer_gone, would_block };

// [one thread per socket end] Sends one message, with `fd` (>= 0) attached.
// MSG_NOSIGNAL: a gone peer is an error return, never SIGPIPE. With
// `wait` false a full socket buffer is would_block instead of a wait: the
// host never blocks on a runner that stopped reading.
SendResult send_message(int socket, const std::vector<char>& message, int fd = -1,
                        bool wait = true) noexcept;
// [one thread per socket end] Receives one message (blocking). Throws
// WireError on a socket error other than the peer's close (empty bytes).
Received receive_message(int socket);

}  // namespace monocle::wire

#endif
