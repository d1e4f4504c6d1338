// One run of the host: frames in from the hardware agent, agents scheduled on
// each, one decision per frame out, a summary at the end.
#ifndef MONOCLE_CORE_SESSION_HPP
#define MONOCLE_CORE_SESSION_HPP

#include "frame_source.hpp"
#include "host_setup.hpp"
#include "message_space.hpp"
#include "run_summary.hpp"

#include <atomic>
#include <filesystem>
#include <optional>
#include <string>

namespace monocle {

struct RunOptions {
  HostSetupOptions setup;
  SourceOptions source;
  std::string out = "-";                          // JSONL decisions, "-" = stdout
  std::optional<std::filesystem::path> summary;   // JSON summary file
  std::optional<std::filesystem::path> messages;  // JSONL message recording
  std::string show_messages = "off";              // off | decisions | all (stderr)
  std::optional<ScheduleKind> schedule;           // overrides the ontology's
  std::optional<uint64_t> max_frames;
};

// Set from a signal handler to end the run after the current frame.
std::atomic<bool>& stop_requested() noexcept;

// Runs to the end of the input (or a stop request). Throws InputError for
// bad configuration or sources before the first frame; after that, problems
// end the run cleanly with everything written so far kept.
RunSummary run_session(const RunOptions& options);

}  // namespace monocle

#endif
