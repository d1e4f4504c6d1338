#include "monocle/core/session.hpp"

#include "monocle/core/agent_instance.hpp"
#include "monocle/core/arbiter.hpp"
#include "monocle/core/cpu_clock.hpp"
#include "monocle/core/decision_writer.hpp"
#include "monocle/core/message_sinks.hpp"
#include "monocle/core/scheduler.hpp"
#include "monocle/core/schedulers.hpp"

#include <monocle/sdk/opencv.hpp>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <fstream>

namespace monocle {
namespace {

monocle_frame to_abi(const CapturedFrame& captured) {
  monocle_frame frame{};
  frame.struct_size = sizeof(frame);
  frame.sequence = captured.sequence;
  frame.timestamp_s = captured.timestamp_s;
  frame.image = sdk::image_view_of(captured.image);
  frame.gray = sdk::image_view_of(captured.gray);
  frame.orientation_known = captured.orientation.has_value() ? 1 : 0;
  if (captured.orientation.has_value()) {
    frame.pitch_deg = captured.orientation->pitch_deg;
    frame.roll_deg = captured.orientation->roll_deg;
  }
  return frame;
}

long peak_rss_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // NOLINT(cppcoreguidelines-pro-type-union-access): glibc declares
                           // ru_maxrss inside a union in struct rusage
}

// "2.35s", "inf" (not approaching) or "none" (the agent has no TTC).
std::string ttc_text(const monocle_result& result) {
  if (result.has_ttc == 0 || std::isnan(result.ttc_s)) return "none";
  if (!std::isfinite(result.ttc_s)) return "inf";
  return fmt::format("{:.2f}s", result.ttc_s);
}

// The agents' results and the host's decision, as messages on the space:
// what the paper's message space agent displays.
void post_frame_messages(MessageSpace& space, const FrameRecord& record) {
  for (const AgentFrameReport& report : record.agents) {
    if (report.ran) {
      space.post(Message{
          report.agent->id(), "", MONOCLE_INFORM, "obstacle",
          fmt::format("obstacle={} ttc={}", report.result.obstacle != 0, ttc_text(report.result)),
          report.result.confidence, record.frame});
    } else if (report.evaluated) {
      space.post(Message{report.agent->id(), "", MONOCLE_INFORM, "confidence", "",
                         report.gate_confidence, record.frame});
    }
  }
  const Decision& decision = record.decision;
  if (decision.agent.has_value()) {
    space.post(Message{"host", *decision.agent, MONOCLE_INFORM, kLeaderConcept,
                       "your result was taken", decision.score, record.frame});
  }
  space.post(
      Message{"host", "", MONOCLE_INFORM, kDecisionConcept,
              fmt::format("obstacle={} agent={} runner_up={}{}", decision.obstacle,
                          decision.agent.value_or("none"), decision.runner_up.value_or("none"),
                          decision.held_by_hysteresis ? " (held)" : ""),
              decision.score, record.frame});
}

void accumulate(std::vector<AgentRunStats>& stats, const std::vector<AgentFrameReport>& reports) {
  for (size_t i = 0; i < reports.size(); ++i) {
    const AgentFrameReport& report = reports[i];
    AgentRunStats& agent = stats[i];
    if (report.evaluated) ++agent.evaluations;
    if (report.ran)
      ++agent.runs;
    else
      ++agent.skipped;
    agent.confidence_cpu_ms += report.confidence_cpu_ms;
    agent.process_cpu_ms += report.process_cpu_ms;
  }
}

}  // namespace

std::atomic<bool>& stop_requested() noexcept {
  static std::atomic<bool> flag{false};
  return flag;
}

RunSummary run_session(const RunOptions& options) {
  PreparedHost host = prepare_host(options.setup);
  const ScheduleKind schedule = options.schedule.value_or(host.ontology.host.schedule);

  // Open everything that can fail on user input before creating any agent.
  std::unique_ptr<FrameSource> source = open_frame_source(options.source);
  JsonLinesWriter decisions(options.out);

  MessageSpace space;
  if (options.show_messages != "off") space.add_sink(make_terminal_sink(options.show_messages));
  if (options.messages.has_value()) space.add_sink(make_recording_sink(options.messages->string()));

  std::vector<std::unique_ptr<AgentInstance>> agents;
  for (const std::string& id : host.active_ids) {
    const auto settings = std::find_if(host.ontology.agents.begin(), host.ontology.agents.end(),
                                       [&](const AgentSettings& a) { return a.id == id; });
    agents.push_back(std::make_unique<AgentInstance>(host.catalog.find(id), *settings, space,
                                                     host.ontology.host.quarantine_after));
  }
  SchedulerOptions scheduling;
  scheduling.realtime = options.source.realtime || source->kind() == SourceKind::camera ||
                        source->kind() == SourceKind::pipeline_or_url;
  scheduling.frame_budget = frame_budget_for(source->nominal_fps());
  scheduling.watchdog = watchdog_for(scheduling.frame_budget);
  std::unique_ptr<Scheduler> scheduler =
      make_scheduler(schedule, agents, host.ontology.host, scheduling);
  Arbiter arbiter(host.ontology.host.hysteresis);

  RunSummary summary;
  summary.source = source->describe();
  summary.schedule = scheduler->name();
  summary.output = options.out == "-" ? "stdout" : options.out;
  for (const auto& agent : agents) {
    AgentRunStats stats;
    stats.id = agent->id();
    summary.agents.push_back(std::move(stats));
  }
  spdlog::info("run: {} agent(s) [{}], schedule {}, source {}", agents.size(),
               fmt::join(host.active_ids, ", "), summary.schedule, summary.source);

  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_s();
  CapturedFrame captured;
  FrameRecord record;
  summary.end_reason = "end of input";
  while (true) {
    if (stop_requested().load()) {
      summary.end_reason = "interrupted";
      break;
    }
    if (options.max_frames.has_value() && summary.frames >= *options.max_frames) {
      summary.end_reason = "--max-frames";
      break;
    }
    if (!source->next(captured)) {
      if (const std::optional<std::string> failure = source->failure(); failure.has_value()) {
        summary.end_reason = "input failed: " + *failure;
        summary.input_failed = true;
      }
      break;
    }
    const monocle_frame frame = to_abi(captured);
    const std::vector<Message> inbox = space.drain();
    scheduler->run_frame(frame, inbox, record.agents);
    record.frame = captured.sequence;
    record.t = captured.timestamp_s;
    record.decision = arbiter.decide(captured.sequence, record.agents);
    decisions.write(to_json(record));
    post_frame_messages(space, record);
    accumulate(summary.agents, record.agents);
    ++summary.frames;
    if (record.decision.obstacle) ++summary.obstacle_frames;
  }
  space.drain();  // show and record the last frame's messages
  space.flush_sinks();

  summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  summary.cpu_s = process_cpu_s() - cpu_start;
  summary.fps = summary.wall_s > 0 ? static_cast<double>(summary.frames) / summary.wall_s : 0.0;
  summary.peak_rss_kib = peak_rss_kib();
  summary.messages = space.posted_count();
  for (size_t i = 0; i < agents.size(); ++i) {
    summary.agents[i].failures = agents[i]->failures();
    summary.agents[i].quarantined = agents[i]->quarantined();
    summary.agents[i].quarantine_reason = agents[i]->quarantine_reason();
  }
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
