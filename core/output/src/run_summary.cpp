#include "monocle/output/run_summary.hpp"

#include <fmt/format.h>

namespace monocle {
namespace {

nlohmann::json latency_json(const std::optional<LatencySummary>& latency) {
  if (!latency.has_value()) return nullptr;
  return {{"decisions", latency->decisions},  {"p50", latency->p50_ms},
          {"p95", latency->p95_ms},           {"p99", latency->p99_ms},
          {"max", latency->max_ms},           {"early_p50", latency->early_p50_ms},
          {"late_p50", latency->late_p50_ms}, {"steady_p99", latency->steady_p99_ms}};
}

nlohmann::json process_wall_json(const std::optional<LatencySummary>& wall) {
  if (!wall.has_value()) return nullptr;
  return {{"calls", wall->decisions},
          {"p50", wall->p50_ms},
          {"p99", wall->p99_ms},
          {"max", wall->max_ms}};
}

nlohmann::json optional_number(const std::optional<double>& value) {
  if (!value.has_value()) return nullptr;
  return *value;
}

// Every field but the optional ones.
nlohmann::json required_fields(const RunSummary& summary) {
  nlohmann::json agents = nlohmann::json::array();
  for (const AgentRunStats& agent : summary.agents) {
    agents.push_back({{"id", agent.id},
                      {"evaluations", agent.evaluations},
                      {"runs", agent.runs},
                      {"skipped", agent.skipped},
                      {"failures", agent.failures},
                      {"restarts", agent.restarts},
                      {"isolation", agent.isolation},
                      {"confidence_cpu_ms", agent.confidence_cpu_ms},
                      {"process_cpu_ms", agent.process_cpu_ms},
                      {"process_wall_ms", process_wall_json(agent.process_wall)},
                      {"cpu_ms_per_frame", summary.frames > 0
                                               ? (agent.confidence_cpu_ms + agent.process_cpu_ms) /
                                                     static_cast<double>(summary.frames)
                                               : 0.0},
                      {"quarantined", agent.quarantined},
                      {"quarantine_reason", agent.quarantine_reason}});
  }
  return {{"schema", kSummarySchemaVersion},
          {"source", summary.source},
          {"schedule", summary.schedule},
          {"output", summary.output},
          {"frames", summary.frames},
          {"obstacle_frames", summary.obstacle_frames},
          {"unknown_frames", summary.unknown_frames},
          {"frames_skipped", summary.frames_skipped},
          {"frames_dropped", summary.frames_dropped},
          {"latency_ms", latency_json(summary.latency)},
          {"messages", summary.messages},
          {"wall_s", summary.wall_s},
          {"cpu_s", summary.cpu_s},
          {"fps", summary.fps},
          {"cpu_ms_per_frame",
           summary.frames > 0 ? summary.cpu_s * 1e3 / static_cast<double>(summary.frames) : 0.0},
          {"peak_rss_kib", summary.peak_rss_kib},
          {"end_reason", summary.end_reason},
          {"input_failed", summary.input_failed},
          {"output_failed", summary.output_failed},
          {"agents", agents}};
}

nlohmann::json input_json(const LiveInputAccount& input) {
  return {{"address", input.address},
          {"received", input.received},
          {"malformed", input.malformed},
          {"out_of_order", input.out_of_order},
          {"unknown_frames", input.unknown_frames}};
}

std::string input_text(const char* flag, const LiveInputAccount& input) {
  return fmt::format(
      "  {} {}: {} sample(s) received, {} malformed dropped, {} out of order dropped, unknown "
      "on {} frame(s)\n",
      flag, input.address, input.received, input.malformed, input.out_of_order,
      input.unknown_frames);
}

}  // namespace

nlohmann::json to_json(const RunSummary& summary) {
  nlohmann::json json = required_fields(summary);
  if (summary.publish.has_value()) {
    const PublishAccount& publish = *summary.publish;
    json["publish"] = {{"target", publish.target},
                       {"queued", publish.queued},
                       {"sent", publish.sent},
                       {"dropped", publish.dropped},
                       {"connections", publish.connections}};
  }
  // New optional fields: the schema version stays (docs/output.md).
  if (summary.first_frame_ms.has_value()) json["first_frame_ms"] = *summary.first_frame_ms;
  json["frame_period_ms"] = optional_number(summary.frame_period_ms);
  if (const std::optional<LatencyBound>& bound = summary.latency_bound; bound.has_value()) {
    json["slowest_estimation"] = {{"agent", bound->slowest_agent},
                                  {"p99_ms", bound->slowest_estimation_ms}};
    json["latency_bound_ms"] = bound->bound_ms;
  } else {
    json["slowest_estimation"] = nullptr;
    json["latency_bound_ms"] = nullptr;
  }
  if (const std::optional<LiveViewSummary>& live = summary.live_view; live.has_value()) {
    json["live_view"] = {{"url", live->url},
                         {"clients", live->clients},
                         {"pictures", live->pictures},
                         {"dropped", live->dropped}};
  }
  if (summary.imu_input.has_value() || summary.odometry_input.has_value()) {
    nlohmann::json inputs = nlohmann::json::object();
    if (summary.imu_input.has_value()) inputs["imu"] = input_json(*summary.imu_input);
    if (summary.odometry_input.has_value())
      inputs["odometry"] = input_json(*summary.odometry_input);
    json["inputs"] = std::move(inputs);
  }
  return json;
}

std::string to_text(const RunSummary& summary) {
  std::string text = fmt::format(
      "monocle: {} frames from {} ({}), {} with an obstacle, {} unknown; {:.2f} s wall, {:.1f} "
      "fps, "
      "{:.2f} s CPU ({:.2f} ms/frame), peak memory {} MiB; schedule {}; decisions in {}\n",
      summary.frames, summary.source, summary.end_reason, summary.obstacle_frames,
      summary.unknown_frames, summary.wall_s, summary.fps, summary.cpu_s,
      summary.frames > 0 ? summary.cpu_s * 1e3 / static_cast<double>(summary.frames) : 0.0,
      summary.peak_rss_kib / 1024, summary.schedule, summary.output);
  if (summary.frames_skipped > 0) {
    text += fmt::format("  {} input frame(s) skipped as undecodable (--skip-bad-frames)\n",
                        summary.frames_skipped);
  }
  if (summary.frames_dropped > 0) {
    text += fmt::format(
        "  {} input frame(s) dropped: the run fell behind the source (latest "
        "frame wins)\n",
        summary.frames_dropped);
  }
  if (summary.latency.has_value()) {
    const LatencySummary& latency = *summary.latency;
    text += fmt::format(
        "  latency capture to decision: p50 {:.1f} ms  p95 {:.1f} ms  p99 {:.1f} ms  max {:.1f} "
        "ms\n",
        latency.p50_ms, latency.p95_ms, latency.p99_ms, latency.max_ms);
  }
  if (summary.latency_bound.has_value() && summary.frame_period_ms.has_value()) {
    const LatencyBound& bound = *summary.latency_bound;
    text += fmt::format(
        "  latency bound: frame period {:.1f} ms + slowest estimation {:.1f} ms ({}, p99) = "
        "{:.1f} ms\n",
        *summary.frame_period_ms, bound.slowest_estimation_ms, bound.slowest_agent, bound.bound_ms);
  }
  for (const AgentRunStats& agent : summary.agents) {
    text += fmt::format(
        "  {:<22} runs {:>6}  skipped {:>6}  failures {:>3}{}  cpu {:8.1f} ms "
        "(check {:.1f}, estimate {:.1f}){}\n",
        agent.id, agent.runs, agent.skipped, agent.failures,
        agent.isolation == "process" ? fmt::format("  restarts {} (own process)", agent.restarts)
                                     : std::string(),
        agent.confidence_cpu_ms + agent.process_cpu_ms, agent.confidence_cpu_ms,
        agent.process_cpu_ms, agent.quarantined ? "  QUARANTINED: " + agent.quarantine_reason : "");
  }
  if (summary.publish.has_value()) {
    const PublishAccount& publish = *summary.publish;
    text += fmt::format("  published to {}: {} of {} messages sent, {} dropped{}\n", publish.target,
                        publish.sent, publish.queued, publish.dropped,
                        publish.connections == 0 ? " (the broker never answered)"
                        : publish.connections > 1
                            ? fmt::format(" ({} reconnections)", publish.connections - 1)
                            : std::string());
  }
  if (const std::optional<LiveViewSummary>& live = summary.live_view; live.has_value()) {
    text += fmt::format(
        "  live view {}: {} client(s), {} picture(s) sent, {} update(s) dropped for slow "
        "clients\n",
        live->url, live->clients, live->pictures, live->dropped);
  }
  if (summary.imu_input.has_value()) text += input_text("--imu", *summary.imu_input);
  if (summary.odometry_input.has_value()) text += input_text("--odometry", *summary.odometry_input);
  return text;
}

}  // namespace monocle
