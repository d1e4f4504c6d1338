// monocle: is something in my way, and how soon do I hit it?
#include "build_commit.hpp"
#include "commands.hpp"

#include <monocle/base/diagnostics.hpp>
#include <monocle/base/status_line.hpp>
#include <monocle/plugin/plugin_library.hpp>
#include <monocle/run/session.hpp>
#include <monocle/schedule/hang_guard.hpp>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <boost/program_options/errors.hpp>
#include <opencv2/core/version.hpp>

#include <malloc.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>

namespace {

std::atomic<int> received_stop_signal{0};  // lock-free, so a signal handler may store it

constexpr const char* kUsage =
    "usage: monocle <command> [options]\n"
    "\n"
    "commands:\n"
    "  run      run the agents on a camera or video and write one decision per frame\n"
    "  check    validate an ontology and the plugins it needs, without opening a source\n"
    "  plugins  list the agent plugins found, with their parameters\n"
    "  eval     score the system and each agent alone against labelled clips\n"
    "  calibrate-confidence\n"
    "           fit what each agent's confidence means on labelled clips, for the\n"
    "           calibrated and fused arbiters\n"
    "  new-agent\n"
    "           make a new agent project (CMake, tests, README) from the SDK's template\n"
    "\n"
    "'monocle <command> --help' shows the command's options; 'monocle --version' the\n"
    "version, commit, agent ABI revisions and OpenCV this build has.\n";

extern "C" void on_stop_signal(int signal) {
  // The first signal ends the run after the current frame, with every output
  // and the summary written; a second one ends the process at once, with
  // what was written so far (each decision and message line is flushed as
  // it is written). Only async-signal-safe calls here.
  int none = 0;
  if (!received_stop_signal.compare_exchange_strong(none, signal)) {
    _exit(monocle::app::kExitSignalBase + signal);
  }
  monocle::stop_requested().store(true);
}

void configure_process() {
  // A reader that goes away (`--out - | head`) must show up as a failed
  // write with a summary, not kill the process silently.
  std::signal(SIGPIPE, SIG_IGN);
  // Touching fresh pages is slow on the machines we run on; keep large
  // per-frame buffers in the heap instead of mmapping and unmapping them.
  mallopt(M_MMAP_THRESHOLD, 64 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
  // Logs go to stderr so that `--out -` leaves stdout to the decisions, and
  // step around the progress line there (base/status_line.hpp).
  spdlog::set_default_logger(
      std::make_shared<spdlog::logger>("monocle", monocle::status_line::make_stderr_log_sink()));
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  // Quiet until the command says otherwise (--log-level, the ontology's
  // host.log_level): warnings and errors only.
  spdlog::set_level(spdlog::level::warn);
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  // A closed terminal or a service manager's reload: end the run as cleanly.
  std::signal(SIGHUP, on_stop_signal);
}

// A call into an in-process agent that never returned was left running
// (schedule/hang_guard.hpp): every output is written and flushed by now,
// and running the process's destructors could unload code or free data
// under that thread, so the process ends here.
int end_process(int code) {
  if (monocle::abandoned_calls_in_process() == 0) return code;
  spdlog::warn("exiting without unloading plugins: {} agent call(s) still running",
               monocle::abandoned_calls_in_process());
  try {
    spdlog::default_logger()->flush();
  } catch (...) {
  }
  std::fflush(nullptr);
  std::_Exit(code);
}

}  // namespace

int monocle::app::stop_signal() noexcept {
  return received_stop_signal.load();
}

int main(int argc, char** argv) {
  configure_process();
  if (argc < 2) {
    std::fputs(kUsage, stderr);
    return monocle::app::kExitBadInput;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "run") return end_process(monocle::app::run_command(args));
    if (command == "check") return monocle::app::check_command(args);
    if (command == "plugins") return monocle::app::plugins_command(args);
    if (command == "eval") return end_process(monocle::app::eval_command(args));
    if (command == "calibrate-confidence")
      return end_process(monocle::app::calibrate_command(args));
    if (command == "new-agent") return monocle::app::new_agent_command(args);
    if (command == "--version" || command == "version") {
      std::fputs(fmt::format("monocle {} (commit {}), agent ABI revisions {}..{}, OpenCV {}\n",
                             MONOCLE_VERSION, monocle::kBuildCommit, monocle::kHostAbiMin,
                             monocle::kHostAbiMax, CV_VERSION)
                     .c_str(),
                 stdout);
      return monocle::app::kExitOk;
    }
    if (command == "--help" || command == "-h" || command == "help") {
      std::fputs(kUsage, stdout);
      return monocle::app::kExitOk;
    }
    std::fprintf(stderr, "monocle: unknown command '%s'\n\n%s", command.c_str(), kUsage);
    return monocle::app::kExitBadInput;
  } catch (const monocle::InputError& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return monocle::app::kExitBadInput;
  } catch (const boost::program_options::error& error) {
    std::fprintf(stderr, "monocle %s: %s (see 'monocle %s --help')\n", command.c_str(),
                 error.what(), command.c_str());
    return monocle::app::kExitBadInput;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "monocle %s: error: %s\n", command.c_str(), error.what());
    return monocle::app::kExitFailure;
  }
}
