#include "monocle/run/session.hpp"

#include "monocle/agent/agent_instance.hpp"
#include "monocle/base/cpu_clock.hpp"
#include "monocle/base/diagnostics.hpp"
#include "monocle/base/opencv_threads.hpp"
#include "monocle/decide/arbiter.hpp"
#include "monocle/decide/measure_age.hpp"
#include "monocle/messages/message_sinks.hpp"
#include "monocle/messages/message_space.hpp"
#include "monocle/output/latency_bound.hpp"
#include "monocle/output/latency_record.hpp"
#include "monocle/plugin/plugin_library.hpp"
#include "monocle/run/gray_reduction.hpp"
#include "monocle/schedule/scheduler.hpp"
#include "monocle/schedule/scheduler_factory.hpp"

#include "frame_geometry.hpp"
#include "fresh_decision.hpp"

#include <monocle/sdk/opencv.hpp>
#include <monocle/sdk/small_gray.hpp>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>

namespace monocle {
namespace {
// What the host derives once per frame for the agents that read it (ABI
// revision 4), in place of each agent deriving its own.
struct DerivedPlanes {
  bool colour = false;      // some agent reads `image` in colour
  bool small_gray = false;  // some agent reads `small_gray`
};

DerivedPlanes derived_planes_for(const std::vector<std::unique_ptr<AgentInstance>>& agents) {
  DerivedPlanes planes;
  for (const std::unique_ptr<AgentInstance>& agent : agents) {
    planes.colour = planes.colour || (agent->reads() & MONOCLE_READS_COLOUR) != 0;
    planes.small_gray = planes.small_gray || (agent->reads() & MONOCLE_READS_SMALL_GRAY) != 0;
  }
  return planes;
}

// The frame as agents see it. `camera` points into the frame's inputs and `danger` into the
// session, valid for as long as the frame is handed out. Without an agent that reads colour,
// `image` is the gray plane, so nothing downstream (a runner's shared memory, a realtime
// copy) moves three channels no one reads.
monocle_frame to_abi(const CapturedFrame& captured, const monocle_camera* camera,
                     const monocle_danger& danger, const std::optional<Orientation>& mounting,
                     const DerivedPlanes& planes) {
  monocle_frame frame{};
  frame.struct_size = sizeof(frame);
  frame.sequence = captured.sequence;
  frame.timestamp_s = captured.timestamp_s;
  frame.gray = sdk::image_view_of(captured.gray);
  frame.image = planes.colour ? sdk::image_view_of(captured.image) : frame.gray;
  // The measured orientation (IMU, --pitch) wins over the mounting one.
  const std::optional<Orientation>& orientation =
      captured.orientation.has_value() ? captured.orientation : mounting;
  frame.orientation_known = orientation.has_value() ? 1 : 0;
  if (orientation.has_value()) {
    frame.pitch_deg = orientation->pitch_deg;
    frame.roll_deg = orientation->roll_deg;
  }
  frame.camera = camera;
  frame.danger = &danger;
  frame.speed_known = captured.speed_mps.has_value() ? 1 : 0;
  frame.speed_mps = captured.speed_mps.value_or(0.0);
  return frame;
}

// Fills the frame's small gray image (revision 4): the gray plane itself when
// it is already about MONOCLE_SMALL_GRAY_WIDTH wide, else reduced into `buffer`.
void add_small_gray(const CapturedFrame& captured, cv::Mat& buffer, monocle_frame& frame) {
  const int factor = sdk::reduction_factor(captured.gray.cols, MONOCLE_SMALL_GRAY_WIDTH);
  if (factor == 1) {
    frame.small_gray = frame.gray;
  } else {
    reduce_gray_by(captured.gray, factor, buffer);
    frame.small_gray = sdk::image_view_of(buffer);
  }
  frame.small_factor = factor;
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
          report.agent_id, "", MONOCLE_INFORM, "obstacle",
          fmt::format("obstacle={} ttc={}", report.result.obstacle != 0, ttc_text(report.result)),
          report.result.confidence, record.frame});
      // The distance beside it, so an agent that learns from the others (the
      // teachers) can pair it with the confidence of the same sender and frame.
      if (report.result.has_distance != 0 && std::isfinite(report.result.distance_m)) {
        space.post(Message{report.agent_id, "", MONOCLE_INFORM, kDistanceConcept,
                           fmt::format("distance={:.3f}m", report.result.distance_m),
                           report.result.distance_m, record.frame});
      }
    } else if (report.evaluated) {
      space.post(Message{report.agent_id, "", MONOCLE_INFORM, "confidence", "",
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

// `process_wall` keeps each agent's process() wall times for the summary's
// latency bound (output/latency_bound.hpp).
void accumulate(std::vector<AgentRunStats>& stats, std::vector<LatencyRecord>& process_wall,
                const std::vector<AgentFrameReport>& reports) {
  for (size_t i = 0; i < reports.size(); ++i) {
    const AgentFrameReport& report = reports[i];
    AgentRunStats& agent = stats[i];
    if (report.evaluated) ++agent.evaluations;
    if (report.ran) {
      ++agent.runs;
      process_wall[i].add_ms(report.process_wall_ms);
    } else {
      ++agent.skipped;
    }
    agent.confidence_cpu_ms += report.confidence_cpu_ms;
    agent.process_cpu_ms += report.process_cpu_ms;
  }
}

// Everything the agents are handed for one frame. Members of the session,
// not locals of step(): a wait for the agents cut short by a stop, or a call
// abandoned by the hang guard, leaves agent work in flight that still reads
// them after step() has returned. Reused frame after frame, until a call is
// abandoned: then they are retired, kept as they are for the rest of the
// process, and later frames get new ones (Scheduler::abandonments).
struct FrameInputs {
  CapturedFrame captured;      // its pixels are the source's buffers
  monocle_camera camera{};     // the frame's camera, when the session has one
  cv::Mat small_gray;          // revision 4's small gray image, when an agent reads it
  monocle_frame frame{};       // the ABI's view of the above
  std::vector<Message> inbox;  // the messages delivered this frame
};

}  // namespace

// floor_detection finds the floor from the camera's pitch; with the
// orientation unknown its confidence stays 0 on every frame, which a user
// would otherwise only discover from the decisions.
void warn_if_orientation_unknown(const PreparedHost& host, const SourceOptions& source,
                                 const SessionOptions& session) {
  if (source.imu.has_value() || source.imu_feed || source.fixed_pitch_deg.has_value()) return;
  // A camera section's mounting pitch is the orientation when nothing
  // measures one (session.cpp), so the agent can run.
  if (host.ontology.camera.has_value() && host.ontology.camera->pitch_deg.has_value()) return;
  constexpr const char* kNeedsPitch = "floor_detection";
  const bool active = session.only.has_value()
                          ? *session.only == kNeedsPitch
                          : std::find(host.active_ids.begin(), host.active_ids.end(),
                                      kNeedsPitch) != host.active_ids.end();
  if (!active) return;
  spdlog::warn(
      "floor_detection is enabled but the camera orientation is unknown (no --imu, no --pitch): "
      "it finds the floor from the camera's pitch, so it cannot run as designed and its "
      "confidence stays 0; pass --imu FILE or --pitch DEG, or disable it in the ontology");
}

bool agents_read_colour(const PreparedHost& host, const std::optional<std::string>& only) {
  const std::vector<std::string> ids =
      only.has_value() ? std::vector<std::string>{*only} : host.active_ids;
  return std::any_of(ids.begin(), ids.end(), [&](const std::string& id) {
    const std::shared_ptr<const PluginLibrary> plugin = host.catalog.find(id);
    // An id the session will refuse (--only of no active agent): colour, as ever.
    return plugin == nullptr || (plugin->schema().reads & MONOCLE_READS_COLOUR) != 0;
  });
}

std::atomic<bool>& stop_requested() noexcept {
  static std::atomic<bool> flag{false};
  return flag;
}

std::shared_ptr<std::atomic<bool>> process_stop_flag() noexcept {
  // The aliasing constructor with no owner: a pointer that frees nothing.
  return {std::shared_ptr<void>(), &stop_requested()};
}

struct Session::State {
  // Declaration order is destruction order reversed: the scheduler (whose
  // threads call into the agents) goes before the agents, the agents before
  // the message space they post to, and the source last.
  std::unique_ptr<FrameSource> source;
  MessageSpace space;
  std::vector<std::string> active_ids;
  std::vector<std::unique_ptr<AgentInstance>> agents;
  DerivedPlanes planes;  // what the agents read beyond the gray plane
  std::unique_ptr<Scheduler> scheduler;
  std::unique_ptr<Arbiter> arbiter;
  bool live = false;  // frames have a deadline: nothing is recomputed for the decision
  std::optional<uint64_t> max_frames;
  std::shared_ptr<std::atomic<bool>> stop;  // SessionOptions::stop
  std::optional<CameraSettings> camera_settings;
  monocle_camera camera{};  // for the current frame size, when camera_settings
  int camera_width = 0;     // the size `camera` was computed for
  int camera_height = 0;
  monocle_danger danger{};
  std::optional<Orientation> mounting;  // the ontology's camera pitch/roll
  std::unique_ptr<FrameInputs> inputs = std::make_unique<FrameInputs>();
  std::deque<std::unique_ptr<FrameInputs>> retired_inputs;  // read by abandoned calls
  uint64_t abandonments_seen = 0;  // the scheduler's count when inputs were last retired
  FrameRecord record;
  RunSummary summary;
  std::vector<LatencyRecord> process_wall;  // per agent, as summary.agents
  std::chrono::steady_clock::time_point wall_start;
  std::chrono::steady_clock::time_point source_opened_at;  // for first_frame_ms
  double cpu_start = 0.0;
  bool over = false;
};

Session::Session(const PreparedHost& host, std::unique_ptr<FrameSource> source,
                 const SessionOptions& options)
    : state_(std::make_unique<State>()) {
  State& state = *state_;
  // Process-wide, before any agent runs. 1 keeps each OpenCV call on the
  // agent's worker: the workers already run the agents side by side, and
  // OpenCV's own pool on top of them only spins (docs/performance.md,
  // "OpenCV's threads").
  apply_opencv_threads(host.ontology.host.opencv_threads);
  state.source = std::move(source);
  state.max_frames = options.max_frames;
  state.stop = options.stop != nullptr ? options.stop : process_stop_flag();
  state.camera_settings = options.camera.has_value() ? options.camera : host.ontology.camera;
  state.danger = danger_for(options.danger.value_or(host.ontology.danger));
  if (state.camera_settings.has_value() && state.camera_settings->pitch_deg.has_value()) {
    state.mounting = Orientation{static_cast<float>(*state.camera_settings->pitch_deg),
                                 static_cast<float>(state.camera_settings->roll_deg)};
  }
  if (options.only.has_value()) {
    if (std::find(host.active_ids.begin(), host.active_ids.end(), *options.only) ==
        host.active_ids.end()) {
      throw InputError({Diagnostic{host.ontology.file,
                                   {},
                                   fmt::format("--only {}: not an active agent; active agents: {}",
                                               *options.only, fmt::join(host.active_ids, ", "))}});
    }
    state.active_ids = {*options.only};
  } else {
    state.active_ids = host.active_ids;
  }
  if (options.show_messages != "off") {
    state.space.add_sink(make_terminal_sink(options.show_messages));
  }
  if (options.messages.has_value()) {
    state.space.add_sink(make_recording_sink(options.messages->string()));
  }
  for (const std::shared_ptr<MessageSink>& sink : options.message_sinks) {
    if (sink) state.space.add_sink(sink);
  }

  for (const std::string& id : state.active_ids) {
    const AgentSettings* settings = host.ontology.find_agent(id);
    state.agents.push_back(std::make_unique<AgentInstance>(
        host.catalog.find(id), *settings, state.space, host.ontology.host.quarantine_after,
        options.learned_state, host.ontology.host.opencv_threads));
  }
  state.planes = derived_planes_for(state.agents);
  spdlog::debug("run: the agents read {}, {}", state.planes.colour ? "colour" : "no colour",
                state.planes.small_gray ? "the small gray image" : "no small gray image");
  SchedulerOptions scheduling;
  scheduling.realtime = options.realtime || state.source->kind() == SourceKind::camera ||
                        state.source->kind() == SourceKind::pipeline_or_url;
  scheduling.frame_budget = frame_budget_for(state.source->nominal_fps());
  scheduling.watchdog = watchdog_for(scheduling.frame_budget);
  scheduling.stop = state.stop.get();
  state.live = scheduling.realtime;
  state.scheduler = make_scheduler(options.schedule.value_or(host.ontology.host.schedule),
                                   state.agents, host.ontology.host, scheduling);
  HostSettings deciding = host.ontology.host;
  deciding.arbiter = options.arbiter.value_or(deciding.arbiter);
  if (deciding.arbiter != ArbiterKind::most_confident && !host.ontology.calibration.has_value()) {
    throw InputError({Diagnostic{host.ontology.file,
                                 {},
                                 fmt::format("arbiter '{}' needs 'calibration: FILE' in section "
                                             "'host' (docs/calibration.md)",
                                             arbiter_name(deciding.arbiter))}});
  }
  state.arbiter = make_arbiter(deciding, host.ontology.calibration);

  state.summary.source = state.source->describe();
  state.summary.schedule = state.scheduler->name();
  for (const auto& agent : state.agents) {
    AgentRunStats stats;
    stats.id = agent->id();
    state.summary.agents.push_back(std::move(stats));
  }
  state.process_wall.resize(state.agents.size());
  spdlog::info("run: {} agent(s) [{}], schedule {}, arbiter {}, source {}", state.agents.size(),
               fmt::join(state.active_ids, ", "), state.summary.schedule,
               arbiter_name(deciding.arbiter), state.summary.source);
  state.summary.end_reason = "end of input";
  state.wall_start = std::chrono::steady_clock::now();
  state.source_opened_at = options.source_opened_at.value_or(state.wall_start);
  state.cpu_start = process_cpu_s();
}

Session::~Session() {
  if (!state_ || !state_->scheduler) return;
  state_->scheduler->settle();
  if (state_->scheduler->abandoned_calls() > 0) {
    // A call abandoned in an agent may still return into the agent, the
    // message space and the frame it was handed: all of it is kept, on
    // purpose, for the rest of the process (schedule/hang_guard.hpp).
    spdlog::warn(
        "{} agent call(s) could not be stopped; the session is kept in memory with its "
        "plugins loaded until the process ends",
        state_->scheduler->abandoned_calls());
    (void)state_.release();  // NOLINT(bugprone-unused-return-value): kept alive on purpose
  }
}

const std::vector<std::string>& Session::agent_ids() const noexcept {
  return state_->active_ids;
}

const CapturedFrame& Session::frame() const noexcept {
  return state_->inputs->captured;
}

uint64_t Session::frames_dropped() const {
  return state_->source->dropped_frames();
}

const FrameRecord* Session::step() {
  State& state = *state_;
  RunSummary& summary = state.summary;
  if (state.over) return nullptr;
  if (state.stop->load()) {
    summary.end_reason = "interrupted";
    state.over = true;
    return nullptr;
  }
  if (state.max_frames.has_value() && summary.frames >= *state.max_frames) {
    summary.end_reason = "--max-frames";
    state.over = true;
    return nullptr;
  }
  if (const uint64_t abandonments = state.scheduler->abandonments();
      abandonments != state.abandonments_seen) {
    // A call abandoned on the last frame may still read it: it keeps that
    // frame's inputs, pixels included, and this frame gets new ones.
    state.abandonments_seen = abandonments;
    state.retired_inputs.push_back(std::move(state.inputs));
    state.inputs = std::make_unique<FrameInputs>();
    state.source->detach_buffers();
  }
  FrameInputs& inputs = *state.inputs;
  if (!state.source->next(inputs.captured)) {
    if (state.stop->load()) {  // a live source's wait, ended by the signal
      summary.end_reason = "interrupted";
      state.over = true;
      return nullptr;
    }
    if (const std::optional<std::string> failure = state.source->failure(); failure.has_value()) {
      summary.end_reason = "input failed: " + *failure;
      summary.input_failed = true;
    }
    state.over = true;
    return nullptr;
  }
  if (!summary.first_frame_ms.has_value()) {
    summary.first_frame_ms = std::chrono::duration<double, std::milli>(
                                 std::chrono::steady_clock::now() - state.source_opened_at)
                                 .count();
  }
  const CapturedFrame& captured = inputs.captured;
  FrameRecord& record = state.record;
  const monocle_camera* camera = nullptr;
  if (state.camera_settings.has_value()) {
    if (captured.image.cols != state.camera_width || captured.image.rows != state.camera_height) {
      state.camera = camera_for(*state.camera_settings, captured.image.cols, captured.image.rows);
      if (const std::optional<std::string> warning = camera_size_warning(
              *state.camera_settings, captured.image.cols, captured.image.rows)) {
        spdlog::warn("{}", *warning);
      }
      state.camera_width = captured.image.cols;
      state.camera_height = captured.image.rows;
    }
    inputs.camera = state.camera;
    camera = &inputs.camera;
  }
  inputs.frame = to_abi(captured, camera, state.danger, state.mounting, state.planes);
  if (state.planes.small_gray) add_small_gray(captured, inputs.small_gray, inputs.frame);
  inputs.inbox = state.space.drain();
  const monocle_frame& frame = inputs.frame;
  const std::vector<Message>& inbox = inputs.inbox;
  if (const std::optional<std::string> failure = state.space.sink_failure()) {
    end_with_output_failure(*failure);
    return nullptr;
  }
  state.scheduler->run_frame(frame, inbox, record.agents);
  if (state.stop->load()) {
    // The wait for the agents was cut short: this frame is not decided.
    summary.end_reason = "interrupted";
    state.over = true;
    return nullptr;
  }
  record.frame = captured.sequence;
  record.t = captured.timestamp_s;
  record.imu_input = captured.imu_input;
  record.odometry_input = captured.odometry_input;
  record.decision = decide_fresh_enough(*state.arbiter, *state.scheduler, state.agents, frame,
                                        record.agents, state.live);
  bring_measures_to(record.decision, captured.timestamp_s, captured.speed_mps);
  post_frame_messages(state.space, record);
  accumulate(summary.agents, state.process_wall, record.agents);
  ++summary.frames;
  if (record.decision.obstacle) ++summary.obstacle_frames;
  if (!record.decision.known) ++summary.unknown_frames;
  return &record;
}

void Session::end_with_output_failure(const std::string& reason) {
  state_->summary.end_reason = "output failed: " + reason;
  state_->summary.output_failed = true;
  state_->over = true;
}

RunSummary Session::finish() {
  State& state = *state_;
  state.over = true;
  // No agent's work may still run while the summary reads the agents.
  state.scheduler->settle();
  state.space.drain();  // show and record the last frame's messages
  state.space.flush_sinks();
  if (const std::optional<std::string> failure = state.space.sink_failure();
      failure && !state.summary.output_failed) {
    end_with_output_failure(*failure);
  }

  RunSummary& summary = state.summary;
  summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - state.wall_start).count();
  summary.cpu_s = process_cpu_s() - state.cpu_start;
  summary.fps = summary.wall_s > 0 ? static_cast<double>(summary.frames) / summary.wall_s : 0.0;
  summary.peak_rss_kib = peak_rss_kib();
  summary.messages = state.space.posted_count();
  summary.frames_skipped = state.source->skipped_frames();
  summary.frames_dropped = state.source->dropped_frames();
  for (size_t i = 0; i < state.agents.size(); ++i) {
    summary.agents[i].failures = state.agents[i]->failures();
    summary.agents[i].restarts = state.agents[i]->restarts();
    summary.agents[i].isolation = isolation_name(state.agents[i]->isolation());
    summary.agents[i].quarantined = state.agents[i]->quarantined();
    summary.agents[i].quarantine_reason = state.agents[i]->quarantine_reason();
    summary.agents[i].process_wall = state.process_wall[i].summary();
  }
  if (const double fps = state.source->nominal_fps(); fps > 0.0) {
    summary.frame_period_ms = 1000.0 / fps;
  }
  summary.latency_bound = latency_bound(summary.frame_period_ms, summary.agents);
  return summary;
}

}  // namespace monocle
