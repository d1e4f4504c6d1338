#include "monocle/isolation/wire.hpp"

#include <sys/socket.h>
#include <sys/uio.h>

#include <cerrno>
#include <limits>

namespace monocle::wire {

WireWriter::WireWriter(Op op) {
  bytes_.reserve(256);
  pod(Header{static_cast<uint32_t>(op), 0});
}

WireWriter& WireWriter::text(std::string_view value) {
  if (value.size() > kMaxWireMessage) value = value.substr(0, kMaxWireMessage / 2);
  pod(static_cast<uint32_t>(value.size()));
  bytes_.insert(bytes_.end(), value.begin(), value.end());
  return *this;
}

const std::vector<char>& WireWriter::finish() {
  if (bytes_.size() > kMaxWireMessage) {
    throw WireError("message of " + std::to_string(bytes_.size()) + " bytes exceeds " +
                    std::to_string(kMaxWireMessage));
  }
  const auto payload = static_cast<uint32_t>(bytes_.size() - sizeof(Header));
  std::memcpy(bytes_.data() + offsetof(Header, payload_bytes), &payload, sizeof(payload));
  return bytes_;
}

WireReader::WireReader(const char* data, std::size_t size) : data_(data), size_(size) {
  const auto header = pod<Header>();
  if (header.payload_bytes != size_ - sizeof(Header)) {
    throw WireError("message length " + std::to_string(size_) + " disagrees with its header");
  }
  op_ = static_cast<Op>(header.op);
}

const char* WireReader::take(std::size_t bytes) {
  if (bytes > size_ - at_) throw WireError("message ends early");
  const char* at = data_ + at_;
  at_ += bytes;
  return at;
}

std::string WireReader::text() {
  const auto length = pod<uint32_t>();
  const char* bytes = take(length);
  return {bytes, length};
}

SendResult send_message(int socket, const std::vector<char>& message, int fd, bool wait) noexcept {
  // iovec's base is not const for readv's sake; sendmsg only reads it.
  iovec part{const_cast<char*>(message.data()),  // NOLINT(cppcoreguidelines-pro-type-const-cast)
             message.size()};
  msghdr header{};
  header.msg_iov = &part;
  header.msg_iovlen = 1;
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(int))] = {};
  if (fd >= 0) {
    header.msg_control = control;
    header.msg_controllen = sizeof(control);
    cmsghdr* rights = CMSG_FIRSTHDR(&header);
    rights->cmsg_level = SOL_SOCKET;
    rights->cmsg_type = SCM_RIGHTS;
    rights->cmsg_len = CMSG_LEN(sizeof(int));
    std::memcpy(CMSG_DATA(rights), &fd, sizeof(int));
  }
  for (;;) {
    const ssize_t sent = ::sendmsg(socket, &header, MSG_NOSIGNAL | (wait ? 0 : MSG_DONTWAIT));
    if (sent >= 0) {
      return static_cast<std::size_t>(sent) == message.size() ? SendResult::sent
                                                              : SendResult::peer_gone;
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK) return SendResult::would_block;
    if (errno != EINTR) return SendResult::peer_gone;
  }
}

Received receive_message(int socket) {
  Received received;
  received.bytes.resize(kMaxWireMessage);
  iovec part{received.bytes.data(), received.bytes.size()};
  msghdr header{};
  header.msg_iov = &part;
  header.msg_iovlen = 1;
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(int))] = {};
  header.msg_control = control;
  header.msg_controllen = sizeof(control);
  ssize_t got = -1;
  for (;;) {
    got = ::recvmsg(socket, &header, MSG_CMSG_CLOEXEC);
    if (got >= 0 || errno != EINTR) break;
  }
  if (got < 0) {
    if (errno == ECONNRESET) {
      received.bytes.clear();
      return received;
    }
    throw WireError(std::string("recvmsg failed: ") + std::strerror(errno));
  }
  for (cmsghdr* item = CMSG_FIRSTHDR(&header); item != nullptr; item = CMSG_NXTHDR(&header, item)) {
    if (item->cmsg_level == SOL_SOCKET && item->cmsg_type == SCM_RIGHTS) {
      int fd = -1;
      std::memcpy(&fd, CMSG_DATA(item), sizeof(int));
      received.fd.reset(fd);
    }
  }
  if ((header.msg_flags & MSG_TRUNC) != 0) throw WireError("message longer than the limit");
  received.bytes.resize(static_cast<std::size_t>(got));
  if (got > 0 && static_cast<std::size_t>(got) < sizeof(Header)) {
    throw WireError("message shorter than its header");
  }
  return received;
}

}  // namespace monocle::wire
