// One monocle-agent-runner child process and the host's end of its socket:
// started with posix_spawn (safe from a multi-threaded host), reaped when its
// owner goes, killed if it does not leave on its own.
#ifndef MONOCLE_ISOLATION_RUNNER_PROCESS_HPP
#define MONOCLE_ISOLATION_RUNNER_PROCESS_HPP

#include "monocle/isolation/unique_fd.hpp"

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>

namespace monocle {

// The runner executable: in installed_bin_folder() (build/bin and an
// install's bin alike, also for libmonocle), as the plugin folder is found
// relative to it.
std::filesystem::path runner_executable();

// How a child ended, in words: "exited with code 3", "killed by signal 11
// (Segmentation fault)".
std::string describe_wait_status(int status);

// [one owner thread at a time] Not copyable; moving is not needed.
class RunnerProcess {
 public:
  // Starts `runner` for `plugin` (the agent `agent_id`), its socket as fd 3,
  // stdin /dev/null, stdout and stderr the host's. `opencv_threads` is the
  // host's host.opencv_threads, for the runner to apply (0: OpenCV's
  // default). Throws std::system_error.
  RunnerProcess(const std::filesystem::path& runner, const std::filesystem::path& plugin,
                const std::string& agent_id, int opencv_threads = 0);
  RunnerProcess(const RunnerProcess&) = delete;
  RunnerProcess& operator=(const RunnerProcess&) = delete;
  RunnerProcess(RunnerProcess&&) = delete;
  RunnerProcess& operator=(RunnerProcess&&) = delete;
  // Closes the socket (the runner leaves on end of input), waits a moment,
  // then kills and reaps: no zombie outlives its owner.
  ~RunnerProcess();

  [[nodiscard]] int socket() const noexcept { return socket_.get(); }
  [[nodiscard]] pid_t pid() const noexcept { return pid_; }
  // The child's resident memory in bytes (/proc/PID/statm), 0 when unknown.
  [[nodiscard]] uint64_t resident_bytes() const noexcept;
  // Kills the child (SIGKILL) and reaps it; returns how it ended (a child
  // that had died already, e.g. of SIGSEGV, is reported as that). Safe twice.
  std::string kill_and_reap() noexcept;

 private:
  UniqueFd socket_;
  pid_t pid_ = -1;
  std::optional<std::string> ended_;  // set once reaped
};

}  // namespace monocle

#endif
