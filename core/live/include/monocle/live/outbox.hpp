// What one browser or Foxglove connection is still to be sent. Bounded, so a
// slow or vanished client costs memory once and never holds anything up:
// messages (decisions, the message space) are kept up to a capacity, the
// oldest let go when a new one arrives; a picture is only ever the latest,
// a newer one replacing one not yet sent. Everything let go is counted.
#ifndef MONOCLE_LIVE_OUTBOX_HPP
#define MONOCLE_LIVE_OUTBOX_HPP

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>

namespace monocle {

struct OutboxItem {
  std::shared_ptr<const std::string> data;  // shared between clients, kept until written
  bool binary = false;
  uint64_t updates = 1;  // what it carries: a page's batch holds several
};

class Outbox {
 public:
  explicit Outbox(size_t capacity);

  void push(OutboxItem item);
  void set_picture(OutboxItem item);
  // Messages first, in order, then the picture; nothing when empty.
  [[nodiscard]] std::optional<OutboxItem> next();
  [[nodiscard]] uint64_t dropped() const noexcept { return dropped_; }
  // Updates waiting, in messages and the picture.
  [[nodiscard]] uint64_t pending() const noexcept;

 private:
  size_t capacity_;
  std::deque<OutboxItem> messages_;
  std::optional<OutboxItem> picture_;
  uint64_t dropped_ = 0;
};

}  // namespace monocle

#endif
