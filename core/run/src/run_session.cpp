#include "monocle/run/run_session.hpp"

#include "monocle/base/json_lines_writer.hpp"
#include "monocle/output/decision_json.hpp"
#include "monocle/view/overlay.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <fstream>

namespace monocle {
namespace {

// floor_detection finds the floor from the camera's pitch; with the
// orientation unknown its confidence stays 0 on every frame, which a user
// would otherwise only discover from the decisions.
void warn_if_orientation_unknown(const PreparedHost& host, const RunOptions& options) {
  if (options.source.imu.has_value() || options.source.fixed_pitch_deg.has_value()) return;
  constexpr const char* kNeedsPitch = "floor_detection";
  const bool active = options.session.only.has_value()
                          ? *options.session.only == kNeedsPitch
                          : std::find(host.active_ids.begin(), host.active_ids.end(),
                                      kNeedsPitch) != host.active_ids.end();
  if (!active) return;
  spdlog::warn(
      "floor_detection is enabled but the camera orientation is unknown (no --imu, no --pitch): "
      "it finds the floor from the camera's pitch, so it cannot run as designed and its "
      "confidence stays 0; pass --imu FILE or --pitch DEG, or disable it in the ontology");
}

}  // namespace

RunSummary run_session(const RunOptions& options) {
  const PreparedHost host = prepare_host(options.setup);

  // Open everything that can fail on user input before creating any agent.
  std::unique_ptr<FrameSource> source = open_frame_source(options.source);
  JsonLinesWriter decisions(options.out);
  std::optional<OverlayVideo> overlay;
  if (options.overlay.has_value()) overlay.emplace(*options.overlay, source->nominal_fps());
  warn_if_orientation_unknown(host, options);

  SessionOptions session_options = options.session;
  session_options.realtime = options.source.realtime;
  Session session(host, std::move(source), session_options);
  while (const FrameRecord* record = session.step()) {
    decisions.write(to_json(*record));
    if (!overlay.has_value()) continue;
    try {
      overlay->write(session.frame().image, *record);
    } catch (const std::exception& error) {
      // A picture of the run must not end it: the decisions go on.
      spdlog::error("overlay: {}; the run goes on without it", error.what());
      overlay.reset();
    }
  }
  RunSummary summary = session.finish();
  summary.output = options.out == "-" ? "stdout" : options.out;

  if (options.summary.has_value()) {
    std::ofstream file(*options.summary);
    if (!file) {
      spdlog::error("cannot write the summary to {}; check that its folder exists",
                    options.summary->string());
    } else {
      file << to_json(summary).dump(2) << '\n';
    }
  }
  return summary;
}

}  // namespace monocle
