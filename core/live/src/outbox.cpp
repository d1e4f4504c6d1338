#include "monocle/live/outbox.hpp"

#include <algorithm>
#include <utility>

namespace monocle {

Outbox::Outbox(size_t capacity) : capacity_(std::max<size_t>(capacity, 1)) {}

void Outbox::push(OutboxItem item) {
  if (messages_.size() >= capacity_) {
    messages_.pop_front();
    ++dropped_;
  }
  messages_.push_back(std::move(item));
}

void Outbox::set_picture(OutboxItem item) {
  if (picture_.has_value()) ++dropped_;
  picture_ = std::move(item);
}

std::optional<OutboxItem> Outbox::next() {
  if (!messages_.empty()) {
    OutboxItem item = std::move(messages_.front());
    messages_.pop_front();
    return item;
  }
  std::optional<OutboxItem> picture = std::move(picture_);
  picture_.reset();
  return picture;
}

size_t Outbox::pending() const noexcept {
  return messages_.size() + (picture_.has_value() ? 1 : 0);
}

}  // namespace monocle
