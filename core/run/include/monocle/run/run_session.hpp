// `monocle run`: a whole session from a config file to a decisions file
// (one flushed JSON line per frame) and an optional summary file.
#ifndef MONOCLE_RUN_RUN_SESSION_HPP
#define MONOCLE_RUN_RUN_SESSION_HPP

#include "monocle/hardware/frame_source.hpp"
#include "monocle/live/serve_address.hpp"
#include "monocle/output/run_summary.hpp"
#include "monocle/publish/mqtt_publisher.hpp"
#include "monocle/run/host_setup.hpp"
#include "monocle/run/live_inputs.hpp"
#include "monocle/run/session.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace monocle {

struct RunOptions {
  HostSetupOptions setup;
  SourceOptions source;
  // --imu / --odometry given as an MQTT topic or a UDP port (then
  // source.imu / source.odometry are unset).
  LiveInputOptions inputs;
  SessionOptions session;                        // `realtime` follows source.realtime
  std::string out = "-";                         // JSONL decisions, "-" = stdout
  std::optional<std::filesystem::path> summary;  // JSON summary file
  std::optional<std::filesystem::path> overlay;  // overlay video (.mp4 or .avi), view/overlay.hpp
  // --publish: every decision, agents' report and message to an MQTT broker
  // (publish/mqtt_publisher.hpp); its config_digest is filled in here.
  std::optional<MqttPublishOptions> publish;
  // The progress line on stderr (output/progress.hpp); the caller turns it on
  // only when stderr is a terminal.
  bool progress = false;
  // The live view and the Foxglove WebSocket server (live/live_server.hpp).
  std::optional<ServeAddress> serve;
};

// Runs to the end of the input (or a stop request). Throws InputError for
// bad configuration, sources or output files before the first frame; after
// that, problems end the run cleanly with everything written so far kept.
// Each decision line is written before its frame's overlay is drawn, and
// drawing only reads the record: the overlay never changes a decision.
RunSummary run_session(const RunOptions& options);

}  // namespace monocle

#endif
