#include "host_link.hpp"

#include <deque>
#include <mutex>

namespace monocle {

HostLink& new_host_link() {
  // Function-local statics that are never destroyed: a plugin thread may
  // call a service while the process exits. A deque never moves what it holds.
  static std::mutex& mutex = *new std::mutex;  // NOLINT: never freed, on purpose
  static std::deque<HostLink>& links = *new std::deque<HostLink>;  // NOLINT: never freed
  const std::lock_guard lock(mutex);
  return links.emplace_back();
}

}  // namespace monocle
