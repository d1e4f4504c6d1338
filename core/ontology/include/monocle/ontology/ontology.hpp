// The ontology: the YAML file that says which agents run, with which weights,
// execution periods and parameters, and how the host behaves, as the typed
// structs it is parsed into once (ontology_parse.hpp) and then checked against
// the plugins' declarations (ontology_bind.hpp). See docs/ontology.md.
#ifndef MONOCLE_ONTOLOGY_ONTOLOGY_HPP
#define MONOCLE_ONTOLOGY_ONTOLOGY_HPP

#include "monocle/base/diagnostics.hpp"
#include "monocle/ontology/confidence_calibration.hpp"

#include <monocle/agent_abi.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace monocle {

// How the agents are run on each frame (docs/scheduling.md): adaptive, each at
// its own execution rate on a worker pool; all_threads, every agent every
// frame in a thread of its own (the paper's baseline); sequential, every
// agent every frame one after another on the calling thread (the reference).
enum class ScheduleKind { adaptive, all_threads, sequential };
// How one answer is chosen from the agents' (docs/ontology.md, 'arbiter'):
// most_confident, the paper's highest confidence x weight; calibrated, the
// answer most likely right by the calibration; fused, the agents' calibrated
// obstacle probabilities combined in weighted log-odds.
enum class ArbiterKind { most_confident, calibrated, fused };

const char* arbiter_name(ArbiterKind kind) noexcept;

// Where an agent's code runs (docs/ontology.md, 'isolation'): in_process,
// called directly (fastest; a crash in the plugin is the host's crash), or
// process, in a child process of its own (docs/reliability.md) that the host
// restarts or quarantines when it crashes, hangs or outgrows its memory.
enum class IsolationKind { in_process, process };

// Inline: the agent room names it, and test_abi_growth compiles that room
// without the ontology's sources.
inline const char* isolation_name(IsolationKind kind) noexcept {
  return kind == IsolationKind::process ? "process" : "in_process";
}

// What the host does when an agent's child process is lost: start a fresh one
// up to `max` times, waiting backoff_s, 2 x backoff_s, 4 x backoff_s, ...
// before each, then quarantine the agent.
struct RestartPolicy {
  int max = 3;
  double backoff_s = 0.5;
};

struct HostSettings {
  // Searched before MONOCLE_PLUGIN_PATH, the user's and the shipped folders
  // when no --plugin-path is given; resolved against the YAML's folder.
  std::optional<std::filesystem::path> plugin_path;
  ScheduleKind schedule = ScheduleKind::adaptive;
  ArbiterKind arbiter = ArbiterKind::most_confident;
  // The confidence calibration file (resolved against the YAML's folder);
  // needed by the calibrated and fused arbiters.
  std::optional<std::filesystem::path> calibration;
  SourceMark calibration_mark;
  double hysteresis = 0.05;  // 0..1: margin a challenger needs to take over
  int threads = 2;           // worker threads for agents, 1..64
  // Threads each OpenCV call inside an agent may use, 0..64: 1 runs it on
  // the agent's own worker thread (the workers already run agents side by
  // side); 0 leaves OpenCV's default (its own pool over every core).
  int opencv_threads = 1;
  int quarantine_after = 5;  // consecutive failures before an agent is quarantined
  // The agents' isolation unless their own entry says otherwise.
  IsolationKind isolation = IsolationKind::in_process;
  std::string log_level = "warn";
};

// The camera as geometry needs it: where it sits above the floor and how it
// projects. With it an agent can turn an image row into metres along the
// floor (docs/ontology.md, section 'camera').
struct CameraSettings {
  double height_m = 0.0;           // optical centre above the floor
  std::optional<double> hfov_deg;  // horizontal field of view: square pixels, centred
  std::optional<double> fx;        // or the intrinsics, pixels at the source's size;
  std::optional<double> fy;        //   fy defaults to fx,
  std::optional<double> cx;        //   cx, cy to the image centre
  std::optional<double> cy;
  // The image size fx, fy, cx, cy were calibrated at (as ROS's camera_info
  // gives it): frames of another size get them scaled to theirs. Left out,
  // they are taken at whatever size the source delivers.
  std::optional<int> image_width;
  std::optional<int> image_height;
  double k1 = 0.0;  // radial distortion (Brown's model), 0 = none
  double k2 = 0.0;
  std::optional<double> pitch_deg;  // mounting pitch, used when --imu/--pitch give none
  double roll_deg = 0.0;            // mounting roll, with pitch_deg
};

// `camera` for frames of `width` x `height`: intrinsics given with the size
// they were calibrated at are scaled to it, each axis by its own ratio
// (continuous coordinates: the image's corner stays put), and the result
// names no calibrated size (its intrinsics are the frames'). Anything else
// is returned as it is.
[[nodiscard]] CameraSettings intrinsics_at_size(CameraSettings camera, int width,
                                                int height) noexcept;

// When something is in the way: nearer than `distance_m`, or reached sooner
// than `ttc_s`. One definition for every agent and for the evaluation.
struct DangerSettings {
  double distance_m = 1.0;
  double ttc_s = 2.0;  // 0: no TTC rule
};

struct ParamValue {
  std::string key;
  monocle_param_type type = MONOCLE_PARAM_DOUBLE;
  double number = 0.0;  // BOOL (0 or 1), INT, DOUBLE
  // CHOICE: the chosen text. In AgentSettings::given_params (before binding,
  // when the declared type is not known yet) every value keeps the scalar as
  // written, and `type` says how it reads: BOOL for true/false, DOUBLE for a
  // plain number, CHOICE for anything else (including quoted numbers).
  std::string text;
  bool defaulted = false;  // true when the YAML did not set it
};

struct AgentSettings {
  std::string id;
  bool enabled = true;
  double weight = 1.0;  // >= 0; multiplies confidence in the arbiter
  int min_period = 1;   // full estimation at least every max_period frames,
  int max_period = 10;  // at most every min_period frames (1 = every frame)
  // Resolved by the parser: the agent's own 'isolation', else host.isolation.
  IsolationKind isolation = IsolationKind::in_process;
  bool isolation_given = false;  // the agent's entry set it
  RestartPolicy restart;         // isolation: process only
  int memory_limit_mb = 4096;    // isolation: process only: the child's resident memory cap
  // The plugin file that must provide this agent (resolved against the YAML's
  // folder), when another file on the search path declares the same id.
  std::optional<std::filesystem::path> plugin_file;
  std::vector<ParamValue> params;  // after bind_agents: one per declared param, in order
  SourceMark mark;                 // where the agent's entry starts in the YAML
  std::map<std::string, SourceMark> param_marks;        // where each given param was (its key)
  std::map<std::string, SourceMark> param_value_marks;  // where each given param's value was
  std::map<std::string, ParamValue> given_params;       // as read, before binding
};

struct Ontology {
  std::filesystem::path file;
  HostSettings host;
  std::optional<CameraSettings> camera;  // absent: agents cannot measure in metres
  DangerSettings danger;
  std::vector<AgentSettings> agents;  // in file order
  // host.calibration as read and checked against the plugins by
  // bind_calibration: entries for other plugin versions are dropped.
  std::optional<ConfidenceCalibration> calibration;

  [[nodiscard]] std::vector<const AgentSettings*> enabled_agents() const;
  // The agent listed under `id`, or nullptr.
  [[nodiscard]] const AgentSettings* find_agent(std::string_view id) const;
};

}  // namespace monocle

#endif
