#include "monocle/schedule/hang_guard.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <string>
#include <string_view>

namespace monocle {
namespace {

std::atomic<uint64_t>& abandoned() noexcept {
  static std::atomic<uint64_t> count{0};
  return count;
}

}  // namespace

uint64_t abandoned_calls_in_process() noexcept {
  return abandoned().load();
}

void abandon_call(AgentInstance& agent, const char* why, std::chrono::milliseconds running,
                  std::chrono::milliseconds deadline, uint64_t frame) noexcept {
  abandoned().fetch_add(1);
  agent.count_lost_call();
  try {
    const std::string what =
        std::string_view(why) == "interrupted"
            ? fmt::format(
                  "interrupted: the run was stopped while its work on frame {} ran (for "
                  "{} ms)",
                  frame, running.count())
            : fmt::format(
                  "{}: no answer from its work on frame {} within {} ms (running for {} "
                  "ms)",
                  why, frame, deadline.count(), running.count());
    (void)agent.quarantine(what +
                               "; in process, the call cannot be stopped: it is left running and "
                               "the agent is never called again",
                           frame);
  } catch (...) {
    (void)agent.quarantine("hang", frame);
  }
}

}  // namespace monocle
