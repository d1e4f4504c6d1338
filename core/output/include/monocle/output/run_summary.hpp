// The end-of-run account: how much was done and what it cost.
#ifndef MONOCLE_OUTPUT_RUN_SUMMARY_HPP
#define MONOCLE_OUTPUT_RUN_SUMMARY_HPP

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

// Capture-to-decision latency in milliseconds (output/latency_record.hpp).
struct LatencySummary {
  uint64_t decisions = 0;  // how many latencies were measured
  double p50_ms = 0.0;
  double p95_ms = 0.0;
  double p99_ms = 0.0;
  double max_ms = 0.0;
  double early_p50_ms = 0.0;  // median over the first tenth of the decisions
  double late_p50_ms = 0.0;   // median over the last tenth
  // The p99 of every decision but the first, which waits for every agent's
  // first call (their buffers built, caches cold): what the latency bound
  // judges (output/latency_bound.hpp). The p99 itself when there is one.
  double steady_p99_ms = 0.0;
};

struct AgentRunStats {
  std::string id;
  uint64_t evaluations = 0;  // confidence checks that succeeded
  uint64_t runs = 0;         // full estimations that succeeded
  uint64_t skipped = 0;      // frames without a full estimation
  uint64_t failures = 0;
  uint64_t restarts = 0;  // isolation: process: new child processes after one was lost
  std::string isolation = "in_process";
  double confidence_cpu_ms = 0.0;
  double process_cpu_ms = 0.0;
  // The wall time of each successful process() call, as percentiles
  // (`decisions` counts the calls); none when it never ran.
  std::optional<LatencySummary> process_wall;
  bool quarantined = false;
  std::string quarantine_reason;
};

// What --publish sent (publish/decision_publisher.hpp). Every message
// handed to the publisher is either sent or dropped by the end.
struct PublishAccount {
  std::string target;        // the URL, mqtt://HOST:PORT/PREFIX
  uint64_t queued = 0;       // messages handed over (decisions, agents' reports, messages)
  uint64_t sent = 0;         // acknowledged by the broker (QoS 1, 2) or written to it (QoS 0)
  uint64_t dropped = 0;      // the oldest of a full queue while the broker was away, lost with
                             // a connection, or still queued when the run ended without one
  uint64_t connections = 0;  // 2 or more: it reconnected
};

// What the live view (--serve) did over the run.
struct LiveViewSummary {
  std::string url;
  uint64_t clients = 0;   // connections over the run: pages and Foxglove
  uint64_t pictures = 0;  // overlay pictures encoded for them
  uint64_t dropped = 0;   // updates a slow or vanished client did not get
};

// What a live --imu or --odometry (an MQTT topic, a UDP port) received.
struct LiveInputAccount {
  std::string address;          // mqtt://HOST:PORT/TOPIC or udp://HOST:PORT
  uint64_t received = 0;        // samples taken
  uint64_t malformed = 0;       // payloads dropped as malformed
  uint64_t out_of_order = 0;    // samples dropped as sent before the latest taken
  uint64_t unknown_frames = 0;  // frames that found no sample within the timeout
};

// What the live p99 latency is judged against (docs/performance.md): one
// frame period plus the slowest agent's estimation, the p99 of its
// process() wall times (output/latency_bound.hpp says why the p99).
struct LatencyBound {
  std::string slowest_agent;
  double slowest_estimation_ms = 0.0;  // that agent's process() wall time, p99
  double bound_ms = 0.0;               // frame period + slowest_estimation_ms
};

struct RunSummary {
  std::string source;
  std::string schedule;
  std::string output;
  uint64_t frames = 0;
  uint64_t obstacle_frames = 0;
  uint64_t unknown_frames = 0;  // decisions taken while no agent had an estimate
  uint64_t frames_skipped = 0;  // input frames left out as undecodable (--skip-bad-frames)
  uint64_t frames_dropped = 0;  // left out because the run fell behind (latest frame wins)
  uint64_t messages = 0;
  double wall_s = 0.0;
  double cpu_s = 0.0;  // whole process, user + system
  double fps = 0.0;
  long peak_rss_kib = 0;
  // Milliseconds from when the source began to open (the media module
  // loaded, a decoder or pipeline started) to its first frame; none without
  // a frame.
  std::optional<double> first_frame_ms;
  std::string end_reason;      // "end of input", "interrupted", "--max-frames", "input failed: ..."
  bool input_failed = false;   // the source broke off (truncated file, camera gone)
  bool output_failed = false;  // an output could not be written: the run stopped there
  std::vector<AgentRunStats> agents;
  std::optional<PublishAccount> publish;  // with --publish
  std::optional<LatencySummary> latency;  // none when no decision was written
  // The source's frame period (1000 / its nominal fps); none without a rate.
  std::optional<double> frame_period_ms;
  std::optional<LatencyBound> latency_bound;       // output/latency_bound.hpp
  std::optional<LiveViewSummary> live_view;        // with --serve only
  std::optional<LiveInputAccount> imu_input;       // with a live --imu only
  std::optional<LiveInputAccount> odometry_input;  // with a live --odometry only
};

// The version the summary JSON carries as "schema" (docs/output.md); raised
// on the same terms as the decision lines' (decision_json.hpp).
inline constexpr int kSummarySchemaVersion = 1;

nlohmann::json to_json(const RunSummary& summary);
// Several human-readable lines for stderr.
std::string to_text(const RunSummary& summary);

}  // namespace monocle

#endif
