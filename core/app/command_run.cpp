#include "commands.hpp"
#include "default_config.hpp"
#include "options.hpp"

#include <monocle/base/mqtt_url.hpp>
#include <monocle/inputs/live_input_address.hpp>
#include <monocle/live/serve_address.hpp>
#include <monocle/ontology/ontology_parse.hpp>
#include <monocle/ontology/schedule_names.hpp>
#include <monocle/run/run_session.hpp>
#include <monocle/schedule/scheduler_factory.hpp>

#include <spdlog/spdlog.h>

#include <unistd.h>

#include <iostream>
#include <stdexcept>

namespace monocle::app {

namespace po = boost::program_options;

namespace {

ScheduleKind parse_schedule(const std::string& name) {
  if (const std::optional<ScheduleKind> kind = schedule_from_name(name)) return *kind;
  throw po::error("--schedule '" + name + "': use adaptive, all-threads or sequential");
}

// --publish and its companions (docs/mqtt.md); nullopt without --publish.
std::optional<MqttPublishOptions> publish_options(const po::variables_map& values) {
  if (values.count("publish") == 0) {
    for (const char* companion : {"publish-qos", "publish-client-id", "publish-queue"}) {
      if (values.count(companion) > 0 && !values[companion].defaulted()) {
        throw po::error(std::string("--") + companion + " needs --publish");
      }
    }
    return std::nullopt;
  }
  MqttPublishOptions publish;
  const std::string url = values["publish"].as<std::string>();
  try {
    publish.url = parse_mqtt_url(url);
  } catch (const std::invalid_argument& error) {
    throw po::error("--publish '" + url + "': " + error.what() +
                    "; expected mqtt://HOST:PORT/TOPIC_PREFIX, e.g. mqtt://127.0.0.1:1883/robot");
  }
  publish.qos = values["publish-qos"].as<int>();
  if (publish.qos < 0 || publish.qos > 2) throw po::error("--publish-qos must be 0, 1 or 2");
  if (values.count("publish-client-id") > 0) {
    publish.client_id = values["publish-client-id"].as<std::string>();
    if (publish.client_id.empty()) throw po::error("--publish-client-id must not be empty");
  }
  const int64_t queue = values["publish-queue"].as<int64_t>();
  if (queue < 1 || queue > 1000000) throw po::error("--publish-queue must be within 1..1000000");
  publish.queue_capacity = static_cast<size_t>(queue);
  return publish;
}

// --imu or --odometry: a live address (an MQTT topic, a UDP port) or, as
// before, a CSV file. A malformed address is a usage error naming the flag.
void read_input(const po::variables_map& values, const char* flag, const char* payload,
                std::optional<std::filesystem::path>& file, std::optional<LiveInputAddress>& live) {
  if (values.count(flag) == 0) return;
  const std::string text = values[flag].as<std::string>();
  try {
    live = parse_live_input_address(text);
  } catch (const std::invalid_argument& error) {
    throw po::error(std::string("--") + flag + " '" + text + "': " + error.what() +
                    "; expected mqtt://HOST[:PORT]/TOPIC or udp://[HOST:]PORT (JSON " + payload +
                    "), or a CSV file");
  }
  if (!live.has_value()) file = text;
}

void read_inputs(const po::variables_map& values, RunOptions& options) {
  read_input(values, "imu", R"({"t":..,"pitch_deg":..,"roll_deg":..})", options.source.imu,
             options.inputs.imu);
  read_input(values, "odometry", R"({"t":..,"speed_mps":..})", options.source.odometry,
             options.inputs.odometry);
  if (values.count("input-timeout") == 0) return;
  if (!options.inputs.imu.has_value() && !options.inputs.odometry.has_value()) {
    throw po::error("--input-timeout needs a live --imu or --odometry (mqtt:// or udp://)");
  }
  const double timeout = values["input-timeout"].as<double>();
  if (!valid_input_timeout(timeout)) {
    throw po::error("--input-timeout must be within (0, 3600] seconds");
  }
  options.source.input_timeout_s = timeout;
}

}  // namespace

int run_command(const std::vector<std::string>& args) {
  po::options_description description("monocle run");
  // clang-format off
  description.add_options()
    ("help,h", "show this help")
    ("config,c", po::value<std::string>(), "ontology YAML file (default: ./monocle.yaml if there, else the installed default)")
    ("source,s", po::value<std::string>()->required(),
     "video file, folder of images, camera index or /dev/videoN, GStreamer pipeline or stream URL")
    ("out,o", po::value<std::string>()->default_value("-"), "decisions as JSON lines; - = stdout")
    ("imu", po::value<std::string>(),
     "camera orientation: a CSV file (t,pitch_deg,roll_deg), or live from mqtt://HOST[:PORT]/TOPIC "
     "or udp://[HOST:]PORT (docs/sources.md)")
    ("pitch", po::value<float>(), "fixed camera pitch in degrees (0 level, -90 down)")
    ("camera", po::value<std::string>(),
     "camera YAML (sections camera and danger, as a clip's camera.yaml): replaces the "
     "ontology's")
    ("odometry", po::value<std::string>(),
     "forward speed: a CSV file (t,speed_mps), or live from mqtt://HOST[:PORT]/TOPIC or "
     "udp://[HOST:]PORT")
    ("input-timeout", po::value<double>(),
     "seconds after which a live --imu / --odometry value is unknown (default 0.5)")
    ("speed", po::value<double>(), "fixed forward speed in m/s")
    ("fps", po::value<double>(), "frame rate of an image folder (overrides a file's)")
    ("only", po::value<std::string>(), "run this agent alone")
    ("schedule", po::value<std::string>(), "adaptive | all-threads | sequential (overrides the ontology)")
    ("realtime", "pace a file at its frame rate, dropping frames like a camera")
    ("skip-bad-frames",
     "leave out an image of a folder that does not decode (warned about, counted in the "
     "summary) instead of ending the run with exit 1")
    ("plugin-path", po::value<std::vector<std::string>>()->composing(),
     "a plugin folder searched first (repeatable; then MONOCLE_PLUGIN_PATH, the user's and the shipped folder)")
    ("summary", po::value<std::string>(), "write the run summary as JSON here")
    ("overlay", po::value<std::string>(),
     "write every frame with its decision drawn on it as a video here (.mp4 or .avi)")
    ("serve", po::value<std::string>(),
     "serve the live view and the Foxglove WebSocket protocol here: PORT (on 127.0.0.1) or "
     "HOST:PORT (docs/live-view.md)")
    ("messages", po::value<std::string>(), "record the message space as JSON lines here")
    ("publish", po::value<std::string>(),
     "send decisions, agents' reports, messages and a retained status to an MQTT broker: "
     "mqtt://HOST:PORT/TOPIC_PREFIX (docs/mqtt.md)")
    ("publish-qos", po::value<int>()->default_value(1), "MQTT quality of service for --publish: 0, 1 or 2")
    ("publish-client-id", po::value<std::string>(), "MQTT client id for --publish (default monocle-<pid>)")
    ("publish-queue", po::value<int64_t>()->default_value(1000),
     "messages --publish keeps while the broker is away; the oldest are dropped beyond it")
    ("show-messages", po::value<std::string>()->default_value("off"),
     "show the message space on stderr: off | decisions | all")
    ("max-frames", po::value<int64_t>(), "stop after this many frames (1 or more)")
    ("learned-state", po::value<std::string>(),
     "folder where agents keep what they learn from one run to the next (DIR/<agent id>/, "
     "created)")
    ("quiet,q", "no progress line and no summary on stderr (warnings and errors still show)")
    ("log-level", po::value<std::string>(),
     "trace | debug | info | warn | error | off (default: the ontology's host.log_level, "
     "warn when it sets none)");
  // clang-format on
  po::variables_map values;
  if (!parse_options("run", args, description, values)) return kExitOk;

  RunOptions options;
  options.setup.config = choose_config(optional_text(values, "config"), values.count("quiet") > 0);
  options.setup.plugin_paths = plugin_folders(values);
  if (values.count("only") > 0) options.setup.only = values["only"].as<std::string>();
  options.setup.log_level_from_command_line = values.count("log-level") > 0;
  options.source.source = values["source"].as<std::string>();
  read_inputs(values, options);
  if (values.count("pitch") > 0) {
    const float pitch = values["pitch"].as<float>();
    // NaN fails both comparisons, so it is refused too.
    if (!(pitch >= -90.0F && pitch <= 90.0F)) {
      throw po::error("--pitch must be within -90..90 degrees");
    }
    options.source.fixed_pitch_deg = pitch;
  }
  if (values.count("camera") > 0) {
    // Checked like the ontology's own sections; a section the file leaves
    // out keeps the ontology's.
    const CameraFile camera = load_camera_file(values["camera"].as<std::string>(), "--camera");
    options.session.camera = camera.camera;
    options.session.danger = camera.danger;
  }
  if (values.count("speed") > 0) {
    const double speed = values["speed"].as<double>();
    // NaN fails both comparisons, so it is refused too.
    if (!(speed >= -100.0 && speed <= 100.0)) {
      throw po::error("--speed must be within -100..100 m/s");
    }
    options.source.fixed_speed_mps = speed;
  }
  if (values.count("odometry") > 0 && values.count("speed") > 0) {
    throw po::error("--odometry and --speed both give the speed; pass only one");
  }
  if (values.count("imu") > 0 && values.count("pitch") > 0) {
    throw po::error("--imu and --pitch both give the camera orientation; pass only one");
  }
  if (values.count("fps") > 0) {
    const double fps = values["fps"].as<double>();
    if (!(fps > 0.0 && fps <= 1000.0)) throw po::error("--fps must be within (0, 1000]");
    options.source.fps = fps;
  }
  options.source.realtime = values.count("realtime") > 0;
  options.source.skip_bad_frames = values.count("skip-bad-frames") > 0;
  options.out = values["out"].as<std::string>();
  if (values.count("summary") > 0) options.summary = values["summary"].as<std::string>();
  if (values.count("overlay") > 0) options.overlay = values["overlay"].as<std::string>();
  if (values.count("serve") > 0) {
    try {
      options.serve = parse_serve_address(values["serve"].as<std::string>());
    } catch (const std::invalid_argument& error) {
      throw po::error(std::string("--serve ") + error.what());
    }
  }
  if (values.count("messages") > 0) options.session.messages = values["messages"].as<std::string>();
  options.publish = publish_options(values);
  options.session.show_messages = values["show-messages"].as<std::string>();
  if (options.session.show_messages != "off" && options.session.show_messages != "decisions" &&
      options.session.show_messages != "all") {
    throw po::error("--show-messages '" + options.session.show_messages +
                    "': use off, decisions or all");
  }
  if (values.count("schedule") > 0)
    options.session.schedule = parse_schedule(values["schedule"].as<std::string>());
  if (values.count("max-frames") > 0) {
    // Read signed: an unsigned option would take -1 as 2^64 - 1, i.e. no limit.
    const int64_t frames = values["max-frames"].as<int64_t>();
    if (frames < 1) throw po::error("--max-frames must be 1 or more");
    options.session.max_frames = static_cast<uint64_t>(frames);
  }
  if (values.count("learned-state") > 0) {
    options.session.learned_state = values["learned-state"].as<std::string>();
  }
  const bool quiet = values.count("quiet") > 0;
  // The progress line is for a person at a terminal: not in a log file or a
  // pipe, and not when the decisions themselves scroll by on the same terminal.
  const bool decisions_on_terminal = options.out == "-" && ::isatty(STDOUT_FILENO) != 0;
  options.progress = !quiet && ::isatty(STDERR_FILENO) != 0 && !decisions_on_terminal;

  const RunSummary summary = run_session(options);
  if (!quiet) std::cerr << to_text(summary);
  if (summary.output_failed) {
    spdlog::error("run: {}; the decisions written before it are kept", summary.end_reason);
  }
  // Every decision made so far and the summary are written; still, a run
  // stopped by a signal says so the way shells expect (130 for Ctrl-C), and
  // a source that broke off (a truncated file, a camera that disappeared) or
  // an output that could not be written is not a clean end.
  if (const int signal = stop_signal(); signal != 0) return kExitSignalBase + signal;
  return summary.input_failed || summary.output_failed ? kExitFailure : kExitOk;
}

}  // namespace monocle::app
