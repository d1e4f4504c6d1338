#include "monocle/run/run_session.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/base/json_lines_writer.hpp"
#include "monocle/live/live_server.hpp"
#include "monocle/output/decision_json.hpp"
#include "monocle/output/latency_record.hpp"
#include "monocle/output/progress.hpp"
#include "monocle/publish/config_digest.hpp"
#include "monocle/publish/decision_publisher.hpp"
#include "monocle/view/overlay.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iostream>

namespace monocle {
namespace {

// What the progress line counts: a camera or a stream has no end to count
// down to; a file has its frames, or fewer with --max-frames.
struct ProgressPlan {
  bool live = false;
  std::optional<uint64_t> total;
};

ProgressPlan progress_plan(const RunOptions& options, const FrameSource& source) {
  ProgressPlan plan;
  plan.live = source.kind() == SourceKind::camera || source.kind() == SourceKind::pipeline_or_url;
  if (plan.live) return plan;
  plan.total = source.expected_frames();
  if (const std::optional<uint64_t>& most = options.session.max_frames; most.has_value()) {
    plan.total = plan.total.has_value() ? std::min(*plan.total, *most) : *most;
  }
  return plan;
}

}  // namespace

RunSummary run_session(const RunOptions& options) {
  const PreparedHost host = prepare_host(options.setup);

  // Open everything that can fail on user input before creating any agent:
  // the source, the decisions file and the summary file.
  SourceOptions source_options = options.source;
  source_options.stop = options.session.stop.get();  // a live source's wait ends on a signal
  // The overlay video and the live view draw the frames as captured.
  source_options.colour = agents_read_colour(host, options.session.only) ||
                          options.overlay.has_value() || options.serve.has_value();
  LiveInputs inputs(options.inputs, source_options);  // before the source, which reads them
  const auto source_opened_at = std::chrono::steady_clock::now();
  std::unique_ptr<FrameSource> source = open_frame_source(source_options);
  JsonLinesWriter decisions(options.out);
  std::ofstream summary_file;
  if (options.summary.has_value()) {
    summary_file.open(*options.summary);
    if (!summary_file) {
      throw InputError({Diagnostic{*options.summary,
                                   {},
                                   std::string("cannot write the summary file: ") +
                                       std::strerror(errno) + "; check that its folder exists"}});
    }
  }
  std::optional<OverlayVideo> overlay;
  if (options.overlay.has_value()) overlay.emplace(*options.overlay, source->nominal_fps());
  warn_if_orientation_unknown(host, source_options, options.session);
  // Listening before the agents start, so a port in use is a bad input like
  // an unwritable file; declared before the session, so it outlives it.
  std::optional<LiveServer> live;
  if (options.serve.has_value()) {
    live.emplace(*options.serve, options.source.source,
                 options.session.only.has_value() ? std::vector<std::string>{*options.session.only}
                                                  : host.active_ids,
                 source->nominal_fps());
    // Said even with --quiet: with port 0 it is the only way to find the page.
    const std::string url = live->url();
    std::cerr << "monocle: live view at " << url << " (Foxglove: ws://"
              << url.substr(7, url.size() - 8) << ")\n";
  }

  const ProgressPlan plan = progress_plan(options, *source);

  SessionOptions session_options = options.session;
  session_options.realtime = options.source.realtime;
  session_options.source_opened_at = source_opened_at;
  // Before the session, which it outlives: the message space's sink queues into it.
  std::unique_ptr<DecisionPublisher> publisher;
  if (options.publish.has_value()) {
    MqttPublishOptions publish = *options.publish;
    publish.config_digest = config_digest(host.ontology.file);
    try {
      publisher = make_mqtt_publisher(publish);
    } catch (const std::invalid_argument& error) {
      throw InputError({Diagnostic{"--publish", {}, error.what()}});
    }
    session_options.message_sinks.push_back(publisher->message_sink());
  }
  if (live.has_value()) session_options.message_sinks.push_back(live->message_sink());
  Session session(host, std::move(source), session_options);
  std::optional<ProgressLine> progress;
  if (options.progress) progress.emplace(plan.total, plan.live);
  uint64_t frames = 0;
  uint64_t obstacle_frames = 0;
  LatencyRecord latency;
  while (const FrameRecord* record = session.step()) {
    const nlohmann::json line = to_json(*record);
    try {
      decisions.write(line);
    } catch (const OutputError& error) {
      session.end_with_output_failure(error.what());
      continue;  // step() returns nullptr now
    }
    latency.add(std::chrono::steady_clock::now() - session.frame().captured_at);
    inputs.count(*record);
    if (publisher) publisher->publish_decision(line);  // queues: never waits on the broker
    ++frames;
    if (record->decision.obstacle) ++obstacle_frames;
    if (progress.has_value()) progress->update(frames, obstacle_frames, session.frames_dropped());
    if (live.has_value()) live->offer(session.frame().image, *record);
    if (!overlay.has_value()) continue;
    try {
      overlay->write(session.frame().image, *record);
    } catch (const std::exception& error) {
      // An output asked for and not written is a failed run, said at once.
      session.end_with_output_failure(std::string("overlay: ") + error.what());
      overlay.reset();
    }
  }
  if (overlay.has_value()) {
    if (const std::optional<std::string> failure = overlay->close()) {
      session.end_with_output_failure("overlay: " + *failure);
    }
  }
  RunSummary summary = session.finish();
  summary.latency = latency.summary();
  inputs.fill(summary);
  if (publisher) summary.publish = publisher->finish();  // after the last frame's messages
  if (progress.has_value()) progress->finish();
  if (live.has_value()) {
    const LiveServerStats stats = live->stats();
    summary.live_view = LiveViewSummary{live->url(), stats.clients, stats.pictures, stats.dropped};
  }
  summary.output = options.out == "-" ? "stdout" : options.out;

  if (summary_file.is_open()) {
    summary_file << to_json(summary).dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
                 << '\n';
    summary_file.flush();
    if (!summary_file) {
      spdlog::error("cannot write the summary to {}", options.summary->string());
      summary.output_failed = true;
    }
  }
  return summary;
}

}  // namespace monocle
