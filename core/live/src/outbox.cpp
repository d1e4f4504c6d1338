#include "monocle/live/outbox.hpp"

#include <algorithm>
#include <utility>

namespace monocle {

Outbox::Outbox(size_t capacity) : capacity_(std::max<size_t>(capacity, 1)) {}

void Outbox::push(OutboxItem item) {
  if (messages_.size() >= capacity_) {
    dropped_ += messages_.front().updates;
    messages_.pop_front();
  }
  messages_.push_back(std::move(item));
}

void Outbox::set_picture(OutboxItem item) {
  if (picture_.has_value()) dropped_ += picture_->updates;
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

uint64_t Outbox::pending() const noexcept {
  uint64_t updates = picture_.has_value() ? picture_->updates : 0;
  for (const OutboxItem& item : messages_) updates += item.updates;
  return updates;
}

}  // namespace monocle
