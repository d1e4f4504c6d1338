// The monocle command line: one function per sub-command. Each returns the
// process exit code; bad input throws InputError, which main() reports.
#ifndef MONOCLE_APP_COMMANDS_HPP
#define MONOCLE_APP_COMMANDS_HPP

#include <string>
#include <vector>

namespace monocle::app {

// Exit codes: 0 ok, 1 runtime failure, 2 bad input (usage, config, source),
// 128 + the signal after SIGINT (130) or SIGTERM (143), as shells do.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitSignalBase = 128;

// The SIGINT or SIGTERM that asked the process to stop, 0 if none came.
int stop_signal() noexcept;

int run_command(const std::vector<std::string>& args);
int check_command(const std::vector<std::string>& args);
int plugins_command(const std::vector<std::string>& args);
int eval_command(const std::vector<std::string>& args);
int calibrate_command(const std::vector<std::string>& args);
int new_agent_command(const std::vector<std::string>& args);

// Applies --log-level (trace|debug|info|warn|error|off); throws on a bad name.
void set_log_level(const std::string& level);

}  // namespace monocle::app

#endif
