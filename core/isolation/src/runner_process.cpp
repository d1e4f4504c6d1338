#include "monocle/isolation/runner_process.hpp"

#include "monocle/base/install_layout.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstring>
#include <deque>
#include <fstream>
#include <functional>
#include <future>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

extern char** environ;  // NOLINT: POSIX

namespace monocle {
namespace {

constexpr int kChildSocketFd = 3;  // the runner's contract (runner_main.cpp)

// posix_spawn's attribute and file-action objects, destroyed on every path.
struct SpawnSetup {
  posix_spawn_file_actions_t actions{};
  posix_spawnattr_t attributes{};
  SpawnSetup() {
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attributes);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
  SpawnSetup(SpawnSetup&&) = delete;
  SpawnSetup& operator=(SpawnSetup&&) = delete;
  ~SpawnSetup() {
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
  }
};

// Every runner is spawned from this one thread, which lives until the host
// exits: the runner's PR_SET_PDEATHSIG fires when the *thread* that spawned
// it ends, so a runner restarted from a scheduler's thread would otherwise
// be killed when that thread ends, before the host could send it destroy.
// [any thread] spawn() hands the work over and waits for it.
class Spawner {
 public:
  Spawner() : thread_([this] { serve(); }) {}
  Spawner(const Spawner&) = delete;
  Spawner& operator=(const Spawner&) = delete;
  Spawner(Spawner&&) = delete;
  Spawner& operator=(Spawner&&) = delete;
  ~Spawner() {
    {
      const std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }

  static Spawner& instance() {
    static Spawner spawner;
    return spawner;
  }

  // Runs `work` on the spawner thread; returns its result (an errno value).
  int run(const std::function<int()>& work) {
    std::packaged_task<int()> task(work);
    std::future<int> done = task.get_future();
    {
      const std::lock_guard lock(mutex_);
      queue_.push_back(std::move(task));
    }
    wake_.notify_all();
    return done.get();
  }

 private:
  void serve() {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;
      std::packaged_task<int()> task = std::move(queue_.front());
      queue_.pop_front();
      lock.unlock();
      task();
      lock.lock();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::packaged_task<int()>> queue_;
  bool stopping_ = false;
  std::thread thread_;  // last: starts once the rest is ready
};

}  // namespace

std::filesystem::path runner_executable() {
  return installed_bin_folder() / "monocle-agent-runner";
}

std::string describe_wait_status(int status) {
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const int signal_number = WTERMSIG(status);
    const char* name = sigabbrev_np(signal_number);
    return "killed by signal " + std::to_string(signal_number) +
           (name != nullptr ? std::string(" (SIG") + name + ")" : std::string());
  }
  return "ended with wait status " + std::to_string(status);
}

RunnerProcess::RunnerProcess(const std::filesystem::path& runner,
                             const std::filesystem::path& plugin, const std::string& agent_id,
                             int opencv_threads) {
  int ends[2] = {-1, -1};
  if (::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, ends) != 0) {
    throw std::system_error(errno, std::generic_category(), "socketpair for an agent runner");
  }
  socket_.reset(ends[0]);
  const UniqueFd child_end(ends[1]);
  SpawnSetup setup;
  // dup2 onto fd 3 clears close-on-exec there; every other host descriptor
  // is close-on-exec or closed by the runner itself.
  posix_spawn_file_actions_adddup2(&setup.actions, child_end.get(), kChildSocketFd);
  posix_spawn_file_actions_addopen(&setup.actions, 0, "/dev/null", O_RDONLY, 0);
  // The host's signal mask must not leak into the runner (a pool thread may
  // block signals); SIGPIPE and SIGINT back to their defaults.
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&setup.attributes, &none);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&setup.attributes, &defaults);
  // Its own process group: Ctrl-C on the terminal reaches the host only,
  // which then ends the run and its runners in order.
  posix_spawnattr_setpgroup(&setup.attributes, 0);
  posix_spawnattr_setflags(&setup.attributes,
                           POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
  const std::string runner_text = runner.string();
  const std::string plugin_text = plugin.string();
  const std::string parent = std::to_string(::getpid());
  const std::string threads = std::to_string(opencv_threads);
  // posix_spawn takes argv as char* const[] for C's sake; it does not write
  // to the strings.
  // NOLINTBEGIN(cppcoreguidelines-pro-type-const-cast)
  std::vector<char*> argv{
      const_cast<char*>(runner_text.c_str()), const_cast<char*>("--plugin"),
      const_cast<char*>(plugin_text.c_str()), const_cast<char*>("--agent"),
      const_cast<char*>(agent_id.c_str()),    const_cast<char*>("--parent"),
      const_cast<char*>(parent.c_str()),      const_cast<char*>("--opencv-threads"),
      const_cast<char*>(threads.c_str()),     nullptr};
  // NOLINTEND(cppcoreguidelines-pro-type-const-cast)
  const int failed = Spawner::instance().run([&] {
    return ::posix_spawn(&pid_, runner_text.c_str(), &setup.actions, &setup.attributes, argv.data(),
                         environ);
  });
  if (failed != 0) {
    pid_ = -1;
    throw std::system_error(failed, std::generic_category(),
                            "cannot start the agent runner " + runner_text);
  }
}

RunnerProcess::~RunnerProcess() {
  socket_.reset();  // the runner reads end of input and leaves
  if (pid_ <= 0 || ended_.has_value()) return;
  for (int i = 0; i < 100; ++i) {  // up to 1 s for destroy() and a clean exit
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  (void)kill_and_reap();
}

uint64_t RunnerProcess::resident_bytes() const noexcept {
  try {
    std::ifstream statm("/proc/" + std::to_string(pid_) + "/statm");
    uint64_t size_pages = 0;
    uint64_t resident_pages = 0;
    if (!(statm >> size_pages >> resident_pages)) return 0;
    return resident_pages * static_cast<uint64_t>(::sysconf(_SC_PAGESIZE));
  } catch (...) {
    return 0;
  }
}

std::string RunnerProcess::kill_and_reap() noexcept {
  if (ended_.has_value()) return *ended_;
  // A child that already died keeps its own status: SIGKILL does not
  // replace the SIGSEGV of a process that is exiting or a zombie.
  if (pid_ > 0) (void)::kill(pid_, SIGKILL);
  try {
    int status = 0;
    pid_t got = -1;
    do {
      got = ::waitpid(pid_, &status, 0);
    } while (got < 0 && errno == EINTR);
    ended_ = got == pid_ ? describe_wait_status(status) : std::string("ended (not reaped)");
    return *ended_;
  } catch (...) {
    return "ended";
  }
}

}  // namespace monocle
