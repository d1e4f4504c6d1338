// The publisher's outgoing messages between the session's thread, which
// never waits, and the thread that sends them, which may wait on a broker
// that has gone away. Bounded: when full, the oldest message is dropped
// (the freshest decisions are the ones a robot needs) and counted.
#ifndef MONOCLE_PUBLISH_OUTGOING_QUEUE_HPP
#define MONOCLE_PUBLISH_OUTGOING_QUEUE_HPP

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>

namespace monocle {

struct Outgoing {
  std::string topic;
  std::string payload;
  bool retained = false;
};

class OutgoingQueue {
 public:
  explicit OutgoingQueue(size_t capacity);

  // [any thread] Never blocks on the consumer. Returns false when the queue
  // was full and its oldest message was dropped to make room.
  bool push(Outgoing message);

  // [sending thread] The oldest message, waiting up to `timeout` for one;
  // nullopt when none came or close() was called and the queue is empty.
  std::optional<Outgoing> pop(std::chrono::milliseconds timeout);
  // [sending thread] Puts back a message taken but not sent, at the front,
  // unless the queue filled up meanwhile (then it counts as dropped).
  void push_front(Outgoing message);

  // [any thread] Wakes a waiting pop().
  void wake();
  // [any thread] Empties the queue, counting what it held as dropped.
  uint64_t drop_all();

  [[nodiscard]] size_t size() const;
  [[nodiscard]] uint64_t pushed() const;
  [[nodiscard]] uint64_t dropped() const;
  [[nodiscard]] size_t capacity() const noexcept { return capacity_; }

 private:
  const size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Outgoing> messages_;
  uint64_t pushed_ = 0;
  uint64_t dropped_ = 0;
  bool woken_ = false;
};

}  // namespace monocle

#endif
