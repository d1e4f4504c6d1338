#include "public_records.hpp"

#include "monocle/output/decision_json.hpp"

#include <cmath>

namespace monocle::host {
namespace {

// JSON has no infinity and the decision lines write null for it; the
// structs leave such a value out the same way.
std::optional<double> finite(bool present, double value) {
  if (!present || !std::isfinite(value)) return std::nullopt;
  return value;
}

AgentResult agent_result(const AgentFrameReport& report, uint64_t frame) {
  AgentResult agent;
  agent.id = report.agent_id;
  agent.ran = report.ran;
  agent.has_result = report.has_result;
  agent.confidence = report.confidence();
  agent.period = report.period;
  agent.cpu_ms = report.confidence_cpu_ms + report.process_cpu_ms;
  agent.error = report.error;
  agent.quarantined = report.quarantined;
  if (report.has_result) {
    agent.obstacle = report.result.obstacle != 0;
    agent.ttc_s = finite(report.result.has_ttc != 0, report.result.ttc_s);
    agent.distance_m = finite(report.result.has_distance != 0, report.result.distance_m);
    agent.age = report.age(frame);
  }
  return agent;
}

// What JsonLinesWriter writes for a line, without its newline.
std::string json_text(const nlohmann::json& json, int indent) {
  return json.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace

Decision to_public(const FrameRecord& record) {
  const monocle::Decision& decided = record.decision;
  Decision decision;
  decision.frame = record.frame;
  decision.t = record.t;
  decision.known = decided.known;
  decision.obstacle = decided.obstacle;
  decision.agent = decided.agent;
  decision.confidence = decided.confidence;
  decision.ttc_s = decided.ttc_s;
  decision.distance_m = decided.distance_m;
  decision.age = decided.result_age;
  decision.agents.reserve(record.agents.size());
  for (const AgentFrameReport& report : record.agents) {
    decision.agents.push_back(agent_result(report, record.frame));
  }
  decision.json = json_text(to_json(record), -1);
  return decision;
}

Summary to_public(const RunSummary& summary) {
  Summary account;
  account.frames = summary.frames;
  account.obstacle_frames = summary.obstacle_frames;
  account.unknown_frames = summary.unknown_frames;
  account.frames_skipped = summary.frames_skipped;
  account.frames_dropped = summary.frames_dropped;
  account.wall_s = summary.wall_s;
  account.cpu_s = summary.cpu_s;
  account.fps = summary.fps;
  account.first_frame_ms = summary.first_frame_ms;
  if (summary.latency.has_value()) {
    const LatencySummary& latency = *summary.latency;
    account.latency = LatencyAccount{latency.decisions, latency.p50_ms, latency.p95_ms,
                                     latency.p99_ms,    latency.max_ms, latency.steady_p99_ms};
  }
  account.frame_period_ms = summary.frame_period_ms;
  if (summary.latency_bound.has_value()) account.latency_bound_ms = summary.latency_bound->bound_ms;
  account.end_reason = summary.end_reason;
  account.input_failed = summary.input_failed;
  for (const AgentRunStats& stats : summary.agents) {
    account.agents.push_back(
        AgentSummary{stats.id, stats.runs, stats.skipped, stats.failures, stats.restarts,
                     stats.confidence_cpu_ms + stats.process_cpu_ms, stats.quarantined});
  }
  account.text = to_text(summary);
  account.json = json_text(to_json(summary), 2);
  return account;
}

Message to_public(const monocle::Message& message) {
  return Message{message.sender,       message.receiver, performative_name(message.performative),
                 message.concept_name, message.content,  message.value,
                 message.frame};
}

}  // namespace monocle::host
