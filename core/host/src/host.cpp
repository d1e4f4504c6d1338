#include "monocle/host/host.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/base/install_layout.hpp"
#include "monocle/base/status_line.hpp"
#include "monocle/inputs/live_input_address.hpp"
#include "monocle/ontology/ontology_parse.hpp"
#include "monocle/ontology/schedule_names.hpp"
#include "monocle/output/latency_record.hpp"
#include "monocle/run/host_setup.hpp"
#include "monocle/run/live_inputs.hpp"
#include "monocle/run/session.hpp"

#include "message_forwarding.hpp"
#include "public_records.hpp"
#include "pushed_frames.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <stdexcept>

namespace monocle::host {
namespace {

// Every exception of the host's code leaves as an Error with the text the
// command line prints for it (an InputError's what() is its file:line:column
// lines), so a program catches one type.
template <typename Call>
auto guarded(Call&& call) -> decltype(call()) {
  try {
    return call();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& error) {
    throw Error(error.what());
  }
}

// spdlog's own default logger writes to stdout, which may be the program's
// output: the host's logs go to stderr as the command line's do, unless the
// program set a logger of its own.
void log_to_stderr_unless_configured() {
  if (!spdlog::default_logger()->name().empty()) return;
  spdlog::set_default_logger(
      std::make_shared<spdlog::logger>("monocle", status_line::make_stderr_log_sink()));
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  spdlog::set_level(spdlog::level::warn);
}

void set_log_level(const std::string& level) {
  const spdlog::level::level_enum parsed = spdlog::level::from_str(level);
  if (parsed == spdlog::level::off && level != "off") {
    throw Error("log_level '" + level + "': use trace, debug, info, warn, error or off");
  }
  spdlog::set_level(parsed);
}

HostSetupOptions setup_for(const Options& options) {
  if (options.ontology.empty()) throw Error("Options::ontology: no ontology file given");
  HostSetupOptions setup;
  setup.config = options.ontology;
  for (const std::string& folder : options.plugin_paths) setup.plugin_paths.emplace_back(folder);
  if (!options.only.empty()) setup.only = options.only;
  setup.log_level_from_command_line = !options.log_level.empty();
  return setup;
}

SessionOptions session_for(const Options& options) {
  SessionOptions session;
  if (const std::optional<ScheduleKind> kind = schedule_from_name(options.schedule)) {
    session.schedule = *kind;
  } else if (!options.schedule.empty()) {
    throw Error("schedule '" + options.schedule + "': use adaptive, all-threads or sequential");
  }
  if (!options.camera_file.empty()) {
    // Checked like the ontology's own sections, as --camera is.
    const CameraFile camera = load_camera_file(options.camera_file, "--camera");
    session.camera = camera.camera;
    session.danger = camera.danger;
  }
  if (!options.learned_state.empty()) session.learned_state = options.learned_state;
  if (options.on_message) session.message_sinks.push_back(make_forwarding_sink(options.on_message));
  return session;
}

monocle::SourceOptions source_for(const SourceOptions& given) {
  // The ranges `monocle run` checks while parsing its options (NaN fails both
  // comparisons); the rest (fps, two sources of one value, the files) the
  // hardware agent checks when it opens the source.
  const std::optional<double>& pitch = given.pitch_deg;
  if (pitch.has_value() && !(*pitch >= -90.0 && *pitch <= 90.0)) {
    throw Error("pitch_deg must be within -90..90 degrees");
  }
  const std::optional<double>& speed = given.speed_mps;
  if (speed.has_value() && !(*speed >= -100.0 && *speed <= 100.0)) {
    throw Error("speed_mps must be within -100..100 m/s");
  }
  monocle::SourceOptions source;
  source.source = given.source;
  source.fps = given.fps;
  if (!given.imu.empty()) source.imu = given.imu;
  if (given.pitch_deg.has_value()) source.fixed_pitch_deg = static_cast<float>(*given.pitch_deg);
  if (!given.odometry.empty()) source.odometry = given.odometry;
  if (!valid_input_timeout(given.input_timeout_s)) {
    throw Error("input_timeout_s must be within (0, 3600] seconds");
  }
  source.input_timeout_s = given.input_timeout_s;
  source.fixed_speed_mps = given.speed_mps;
  source.realtime = given.realtime;
  source.skip_bad_frames = given.skip_bad_frames;
  return source;
}

// imu and odometry as live addresses (an MQTT topic, a UDP port); a file
// name stays in `source`, which the hardware agent opens.
LiveInputOptions live_inputs_for(const SourceOptions& given) {
  LiveInputOptions inputs;
  const auto read = [](const std::string& text, const char* field) {
    try {
      return parse_live_input_address(text);
    } catch (const std::invalid_argument& error) {
      throw Error(std::string(field) + " '" + text + "': " + error.what() +
                  "; expected mqtt://HOST[:PORT]/TOPIC, udp://[HOST:]PORT or a CSV file");
    }
  };
  if (!given.imu.empty()) inputs.imu = read(given.imu, "imu");
  if (!given.odometry.empty()) inputs.odometry = read(given.odometry, "odometry");
  return inputs;
}

}  // namespace

std::string installed_share_folder() {
  return monocle::installed_share_folder().string();
}

Error::Error(const std::string& what) : std::runtime_error(what) {}
Error::~Error() = default;

struct Host::State {
  State(PreparedHost host, SessionOptions options)
      : prepared(std::move(host)), session_options(std::move(options)) {}

  PreparedHost prepared;
  SessionOptions session_options;
  // The runs' own stop flag (a signal of the program's must not end them);
  // shared with each session, which may outlive the host (Session::~Session).
  std::shared_ptr<std::atomic<bool>> stop = std::make_shared<std::atomic<bool>>(false);
  // The receivers of the open run's live imu / odometry, if any; before the
  // session, so that they outlive it.
  std::optional<LiveInputs> inputs;
  // The open run, if any; `pushed` is its source in push mode (owned by it).
  std::unique_ptr<Session> session;
  PushedFrames* pushed = nullptr;
  // Capture to the decision handed back, as `monocle run` measures capture
  // to the decision line written.
  LatencyRecord latency;

  void require_no_run(const char* call) const {
    if (session) throw Error(std::string(call) + ": a run is open; finish() it first");
  }

  void start(std::unique_ptr<FrameSource> source, SessionOptions options) {
    options.stop = stop;
    session = std::make_unique<Session>(prepared, std::move(source), options);
    latency = LatencyRecord{};
  }

  // The public form of the frame the session just decided.
  std::optional<Decision> decided(const FrameRecord* record) {
    if (record == nullptr) return std::nullopt;
    Decision decision = to_public(*record);
    latency.add(std::chrono::steady_clock::now() - session->frame().captured_at);
    return decision;
  }
};

Host::Host(const Options& options) {
  guarded([&] {
    log_to_stderr_unless_configured();
    if (!options.log_level.empty()) set_log_level(options.log_level);
    SessionOptions session = session_for(options);
    state_ = std::make_unique<State>(prepare_host(setup_for(options)), std::move(session));
  });
}

Host::~Host() = default;
Host::Host(Host&&) noexcept = default;
Host& Host::operator=(Host&&) noexcept = default;

std::vector<std::string> Host::agents() const {
  return state_->prepared.active_ids;
}

void Host::open(const SourceOptions& source) {
  guarded([&] {
    State& state = *state_;
    state.require_no_run("open");
    state.stop->store(false);
    monocle::SourceOptions opening = source_for(source);
    opening.stop = state.stop.get();  // a live source's wait ends on stop()
    // The program sees decisions, never the frames: the agents alone ask for colour.
    opening.colour = agents_read_colour(state.prepared, state.session_options.only);
    state.inputs.reset();  // the last run's
    state.inputs.emplace(live_inputs_for(source), opening);
    std::unique_ptr<FrameSource> frames = open_frame_source(opening);
    SessionOptions options = state.session_options;
    options.realtime = source.realtime;
    if (source.max_frames.has_value()) {
      if (*source.max_frames < 1) throw Error("max_frames must be 1 or more");
      options.max_frames = source.max_frames;
    }
    warn_if_orientation_unknown(state.prepared, opening, options);
    state.pushed = nullptr;
    state.start(std::move(frames), std::move(options));
  });
}

std::optional<Decision> Host::next() {
  return guarded([&]() -> std::optional<Decision> {
    State& state = *state_;
    if (!state.session || state.pushed != nullptr) {
      throw Error("next: no source is open; call open() first");
    }
    return state.decided(state.session->step());
  });
}

void Host::open_push(const PushOptions& options) {
  guarded([&] {
    State& state = *state_;
    state.require_no_run("open_push");
    state.stop->store(false);
    auto frames = std::make_unique<PushedFrames>(options);
    PushedFrames* pushed = frames.get();
    SessionOptions session = state.session_options;
    session.realtime = options.realtime;
    state.start(std::move(frames), std::move(session));
    state.pushed = pushed;
  });
}

std::optional<Decision> Host::push(const Frame& frame) {
  return guarded([&]() -> std::optional<Decision> {
    State& state = *state_;
    if (!state.session) open_push();
    if (state.pushed == nullptr) throw Error("push: a source is open; frames come from it");
    state.pushed->offer(frame);
    return state.decided(state.session->step());
  });
}

void Host::stop() noexcept {
  if (state_) state_->stop->store(true);
}

Summary Host::finish() {
  return guarded([&] {
    State& state = *state_;
    if (!state.session) throw Error("finish: no run is open");
    RunSummary summary = state.session->finish();
    summary.latency = state.latency.summary();
    summary.output = "the program";  // what `monocle run` names its --out file
    state.session.reset();
    state.pushed = nullptr;
    return to_public(summary);
  });
}

}  // namespace monocle::host
