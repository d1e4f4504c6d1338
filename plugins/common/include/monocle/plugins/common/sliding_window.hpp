// A queue of the samples of the last few seconds (push at the back, drop at
// the front) that stops allocating once it has held its longest window: the
// samples live in one vector that only grows, and what was dropped at the
// front is reclaimed by moving the rest down when the vector is full. A
// std::deque, doing the same, allocates a new block every few samples for
// as long as the run lasts (issue 14: no allocation in an agent's steady
// state). Random access and iteration, oldest first, as a deque's.
#ifndef MONOCLE_PLUGINS_COMMON_SLIDING_WINDOW_HPP
#define MONOCLE_PLUGINS_COMMON_SLIDING_WINDOW_HPP

#include <cstddef>
#include <utility>
#include <vector>

namespace monocle::plugins::common {

template <typename T>
class SlidingWindow {
 public:
  using const_iterator = typename std::vector<T>::const_iterator;

  void push_back(T value) {
    if (head_ > 0 && items_.size() == items_.capacity()) reclaim();
    items_.push_back(std::move(value));
  }
  template <typename... Args>
  void emplace_back(Args&&... args) {
    push_back(T(std::forward<Args>(args)...));
  }
  void pop_front() noexcept {
    ++head_;
    if (head_ == items_.size()) clear();
  }
  void clear() noexcept {
    items_.clear();
    head_ = 0;
  }

  [[nodiscard]] bool empty() const noexcept { return size() == 0; }
  [[nodiscard]] std::size_t size() const noexcept { return items_.size() - head_; }
  [[nodiscard]] const T& front() const noexcept { return items_[head_]; }
  [[nodiscard]] const T& back() const noexcept { return items_.back(); }
  [[nodiscard]] const T& operator[](std::size_t index) const noexcept {
    return items_[head_ + index];
  }
  [[nodiscard]] const_iterator begin() const noexcept {
    return items_.begin() + static_cast<std::ptrdiff_t>(head_);
  }
  [[nodiscard]] const_iterator end() const noexcept { return items_.end(); }

 private:
  // Moves the live samples to the start: no allocation, the capacity stays.
  void reclaim() {
    items_.erase(items_.begin(), items_.begin() + static_cast<std::ptrdiff_t>(head_));
    head_ = 0;
  }

  std::vector<T> items_;
  std::size_t head_ = 0;  // items_[0, head_) were dropped
};

}  // namespace monocle::plugins::common

#endif
