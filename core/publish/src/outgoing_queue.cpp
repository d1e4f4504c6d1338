#include "monocle/publish/outgoing_queue.hpp"

#include <stdexcept>

namespace monocle {

OutgoingQueue::OutgoingQueue(size_t capacity) : capacity_(capacity) {
  if (capacity == 0) throw std::invalid_argument("an outgoing queue needs room for 1 message");
}

bool OutgoingQueue::push(Outgoing message) {
  bool kept_all = true;
  {
    const std::lock_guard lock(mutex_);
    ++pushed_;
    if (messages_.size() >= capacity_) {
      messages_.pop_front();
      ++dropped_;
      kept_all = false;
    }
    messages_.push_back(std::move(message));
  }
  ready_.notify_one();
  return kept_all;
}

std::optional<Outgoing> OutgoingQueue::pop(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  ready_.wait_for(lock, timeout, [this] { return !messages_.empty() || woken_; });
  woken_ = false;
  if (messages_.empty()) return std::nullopt;
  Outgoing message = std::move(messages_.front());
  messages_.pop_front();
  return message;
}

void OutgoingQueue::push_front(Outgoing message) {
  const std::lock_guard lock(mutex_);
  if (messages_.size() >= capacity_) {
    ++dropped_;  // newer ones came in while it was out: it is the oldest
    return;
  }
  messages_.push_front(std::move(message));
}

void OutgoingQueue::wake() {
  {
    const std::lock_guard lock(mutex_);
    woken_ = true;
  }
  ready_.notify_all();
}

uint64_t OutgoingQueue::drop_all() {
  const std::lock_guard lock(mutex_);
  const uint64_t count = messages_.size();
  dropped_ += count;
  messages_.clear();
  return count;
}

size_t OutgoingQueue::size() const {
  const std::lock_guard lock(mutex_);
  return messages_.size();
}

uint64_t OutgoingQueue::pushed() const {
  const std::lock_guard lock(mutex_);
  return pushed_;
}

uint64_t OutgoingQueue::dropped() const {
  const std::lock_guard lock(mutex_);
  return dropped_;
}

}  // namespace monocle
