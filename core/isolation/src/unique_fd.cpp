#include "monocle/isolation/unique_fd.hpp"

#include <unistd.h>

namespace monocle {

void UniqueFd::reset(int fd) noexcept {
  // close() is not retried on EINTR: on Linux the descriptor is gone either way.
  if (fd_ >= 0) (void)::close(fd_);
  fd_ = fd;
}

}  // namespace monocle
