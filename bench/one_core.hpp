// Pins the whole process (every thread it has, and so every thread they
// start) to one CPU while it lives, then gives each thread back the CPUs it
// had: "frames per second on one core", measured rather than inferred.
#ifndef MONOCLE_BENCH_ONE_CORE_HPP
#define MONOCLE_BENCH_ONE_CORE_HPP

#include <sched.h>
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace monocle::bench {

class OneCore {
 public:
  OneCore() {
    CPU_ZERO(&saved_);
    if (sched_getaffinity(0, sizeof(saved_), &saved_) != 0) return;
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
      if (CPU_ISSET(cpu, &saved_)) {
        cpu_ = cpu;
        break;
      }
    }
    if (cpu_ < 0) return;
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cpu_, &one);
    for (const pid_t thread : threads()) sched_setaffinity(thread, sizeof(one), &one);
  }
  OneCore(const OneCore&) = delete;
  OneCore& operator=(const OneCore&) = delete;
  OneCore(OneCore&&) = delete;
  OneCore& operator=(OneCore&&) = delete;
  ~OneCore() {
    if (cpu_ < 0) return;
    for (const pid_t thread : threads()) sched_setaffinity(thread, sizeof(saved_), &saved_);
  }

  // The CPU the process runs on, or -1 when pinning was not possible.
  [[nodiscard]] int cpu() const noexcept { return cpu_; }

 private:
  static std::vector<pid_t> threads() {
    std::vector<pid_t> ids;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator("/proc/self/task", error)) {
      ids.push_back(static_cast<pid_t>(std::stol(entry.path().filename().string())));
    }
    return ids;
  }

  cpu_set_t saved_{};
  int cpu_ = -1;
};

}  // namespace monocle::bench

#endif
