// One run of the host over one source: frames in from the hardware agent,
// the agents scheduled on each, the arbiter's decision out, a summary at the
// end. Built from a prepared host (host_setup.hpp), so several sessions (the
// evaluation's modes, say) can share one validated ontology and one set of
// loaded plugins. The caller drives it frame by frame and decides what to do
// with each record (run_session.hpp writes them as JSON lines; `monocle eval`
// scores them in memory).
#ifndef MONOCLE_RUN_SESSION_HPP
#define MONOCLE_RUN_SESSION_HPP

#include "monocle/decide/decision.hpp"
#include "monocle/hardware/frame_source.hpp"
#include "monocle/messages/message_space.hpp"
#include "monocle/output/run_summary.hpp"
#include "monocle/run/host_setup.hpp"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

// Set from a signal handler to end every session that watches it (the
// default, SessionOptions::stop) after its current frame.
std::atomic<bool>& stop_requested() noexcept;
// stop_requested() as a SessionOptions::stop (owning nothing: it is static).
std::shared_ptr<std::atomic<bool>> process_stop_flag() noexcept;

struct SessionOptions {
  std::optional<std::string> only;                // one of the host's active agents, alone
  std::optional<ScheduleKind> schedule;           // overrides the ontology's
  bool realtime = false;                          // pace like a camera (--realtime)
  std::optional<uint64_t> max_frames;             // stop after this many frames
  std::string show_messages = "off";              // off | decisions | all (stderr)
  std::optional<std::filesystem::path> messages;  // JSONL message recording
  // Replace the ontology's camera and danger rule for this session (the
  // evaluation runs each clip with its own sidecar).
  std::optional<CameraSettings> camera;
  std::optional<DangerSettings> danger;
  // Replaces the ontology's arbiter (the evaluation compares them; the
  // calibration runs most_confident). calibrated and fused need the
  // ontology's host.calibration.
  std::optional<ArbiterKind> arbiter;
  // --learned-state DIR: each agent of ABI revision 3 or later may keep what
  // it learnt in DIR/<agent id>/ (created), from one run to the next.
  std::optional<std::filesystem::path> learned_state;
  // The flag that ends the session when set, from any thread: the process's
  // signal flag for the command line; its own for a session that a program
  // embeds (host/host.hpp), which a signal of the program's must not end.
  // Shared, because a session kept in memory after its end (an agent call
  // that could not be stopped, ~Session) still has threads that read it.
  std::shared_ptr<std::atomic<bool>> stop = process_stop_flag();
  // More sinks of the message space: an embedding program's callback, the
  // MQTT publisher (--publish), the live view (--serve).
  std::vector<std::shared_ptr<MessageSink>> message_sinks;
  // When the source began to open (run_session: before open_frame_source),
  // for the summary's first_frame_ms; none: from the session's start.
  std::optional<std::chrono::steady_clock::time_point> source_opened_at;
};

// floor_detection finds the floor from the camera's pitch: warns when it is
// among the agents and nothing gives the orientation (no IMU file, no fixed
// pitch, no mounting pitch in the camera section). Before a session starts.
void warn_if_orientation_unknown(const PreparedHost& host, const SourceOptions& source,
                                 const SessionOptions& session);

// Whether an agent the session would create (`only`, else every active
// agent) reads the colour image (MONOCLE_READS_COLOUR; a plugin of revision
// 3 or older counts as reading it). Known from the plugins' descriptors,
// before the source opens: a run without such an agent, and without an
// output that draws the frames, opens its source with colour off
// (SourceOptions::colour).
[[nodiscard]] bool agents_read_colour(const PreparedHost& host,
                                      const std::optional<std::string>& only);

class Session {
 public:
  // [host-main] Creates the agents of `host` (or `options.only` alone), the
  // scheduler and the arbiter, and takes over `source`. `host` is read here
  // only; the session keeps the plugins it uses loaded by itself. Throws
  // InputError for an `only` that is not an active agent, an arbiter that
  // needs a calibration the ontology has none of, or a message recording
  // that cannot be written, std::runtime_error when an agent's
  // create() fails.
  Session(const PreparedHost& host, std::unique_ptr<FrameSource> source,
          const SessionOptions& options);
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  Session(Session&&) = delete;
  Session& operator=(Session&&) = delete;
  ~Session();

  // [host-main] Runs the next frame through every agent and the arbiter.
  // Returns its record, valid until the next call, or nullptr once the run
  // is over (end of input, the source breaking off, --max-frames, a stop
  // request, the message recording failing): the reason is in finish()'s
  // summary.
  const FrameRecord* step();

  // [host-main] The frame the last record of step() was decided on, valid
  // (like the record) until the next call: what the overlay video draws on.
  // Read it only; the source reuses its buffers.
  [[nodiscard]] const CapturedFrame& frame() const noexcept;

  // [host-main] Shows and records the last messages and returns the run's
  // account. Call once, after step() returned nullptr or to end early.
  RunSummary finish();

  // [host-main] Ends the run because an output the caller writes (the
  // decisions file) failed: step() returns nullptr from now on and the
  // summary says why.
  void end_with_output_failure(const std::string& reason);

  [[nodiscard]] const std::vector<std::string>& agent_ids() const noexcept;

  // [host-main] Frames the source has dropped so far because the run fell
  // behind it (FrameSource::dropped_frames), for the progress line.
  [[nodiscard]] uint64_t frames_dropped() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace monocle

#endif
