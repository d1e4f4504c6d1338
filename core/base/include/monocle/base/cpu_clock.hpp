// CPU time of the calling thread, for per-agent accounting: what an agent
// costs, not how long it waited for a core on a shared machine.
#ifndef MONOCLE_BASE_CPU_CLOCK_HPP
#define MONOCLE_BASE_CPU_CLOCK_HPP

#include <ctime>

namespace monocle {

inline double thread_cpu_ms() noexcept {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

inline double process_cpu_s() noexcept {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

// Measures the thread CPU time of one scope.
class ThreadCpuStopwatch {
 public:
  ThreadCpuStopwatch() noexcept : start_ms_(thread_cpu_ms()) {}
  [[nodiscard]] double elapsed_ms() const noexcept { return thread_cpu_ms() - start_ms_; }

 private:
  double start_ms_;
};

}  // namespace monocle

#endif
