// monocle as a library: the host's session (open a source, run the agents,
// get decisions) inside a program of your own, a ROS node or an app, instead
// of a `monocle run` process beside it. docs/embedding.md shows it in use;
// link monocle::host (CMake) or monocle-host (pkg-config).
//
// This header needs only the C++20 standard library: none of the libraries
// monocle is built with (OpenCV, spdlog, yaml-cpp, nlohmann/json) is needed to
// compile against it.
//
// Threads. A Host is used from one thread at a time (call it the host thread;
// it may change between calls), except stop(), which any thread may call at
// any time. Message callbacks run on the host thread, inside next() or push().
//
// Errors. Every failure is a monocle::host::Error whose what() is the text
// `monocle run` prints for it (bad input: "file:line:column: error: ...", one
// line per problem). Nothing in the library ends the process.
#ifndef MONOCLE_HOST_HOST_HPP
#define MONOCLE_HOST_HOST_HPP

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(MONOCLE_HOST_BUILDING)
#define MONOCLE_HOST_API __attribute__((visibility("default")))
#else
#define MONOCLE_HOST_API
#endif

namespace monocle::host {

// The one exception type of the library.
class MONOCLE_HOST_API Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what);
  Error(const Error&) = default;
  Error& operator=(const Error&) = default;
  Error(Error&&) = default;
  Error& operator=(Error&&) = default;
  ~Error() override;  // out of line: the type's identity lives in the library
};

// A message of the message space (docs/abi.md): what the agents and the host
// say to each other about each frame.
struct Message {
  std::string sender;        // an agent id, or "host"
  std::string receiver;      // an agent id; empty: everyone
  std::string performative;  // "inform", "request", ...
  std::string concept_name;  // "obstacle", "distance", "decision", ...
  std::string content;       // free text
  double value = 0.0;
  std::uint64_t frame = 0;
};

// Called once per message, in posting order, on the host thread, inside
// next() or push(); the message is valid during the call only. An exception
// it throws is logged and dropped: the run goes on.
using MessageHandler = std::function<void(const Message&)>;

// What `monocle run` reads before the first frame. Empty strings mean "not
// given", as an option left out of the command line.
struct Options {
  std::string ontology;                   // the ontology YAML file (--config); required
  std::vector<std::string> plugin_paths;  // searched first, in order (--plugin-path)
  std::string camera_file;                // camera and danger sections (--camera)
  std::string only;                       // run this agent alone (--only)
  std::string schedule;                   // "adaptive", "all-threads" or "sequential"
  std::string learned_state;              // agents keep what they learn here (--learned-state)
  std::string log_level;                  // trace .. off (--log-level); else the ontology's
  MessageHandler on_message;              // every message of the space; empty: none
};

// A source to open, as `monocle run` takes it (docs/sources.md).
struct SourceOptions {
  std::string source;  // video file, image folder, camera index or /dev/videoN, pipeline, URL
  std::optional<double> fps;  // --fps (needed for an image folder)
  // --imu: a CSV file (t,pitch_deg,roll_deg), or live from mqtt://HOST[:PORT]/TOPIC or
  // udp://[HOST:]PORT (docs/sources.md); a live input's age is in Decision::json's "inputs".
  std::string imu;
  std::optional<double> pitch_deg;  // --pitch
  std::string odometry;             // --odometry: a CSV file (t,speed_mps), or live as imu
  double input_timeout_s = 0.5;     // --input-timeout: a live value older than this is unknown
  std::optional<double> speed_mps;  // --speed
  bool realtime = false;            // --realtime: pace a file like a camera
  bool skip_bad_frames = false;     // --skip-bad-frames
  std::optional<std::uint64_t> max_frames;  // --max-frames
};

enum class PixelFormat { bgr8, rgb8, gray8 };

// A frame of the program's own, for push(). Borrowed: read during push() only.
struct Frame {
  int width = 0;
  int height = 0;
  std::size_t stride = 0;  // bytes from one row to the next, at least width x channels
  const std::uint8_t* data = nullptr;
  PixelFormat format = PixelFormat::bgr8;
  double timestamp_s = 0.0;         // seconds, not decreasing from frame to frame
  std::optional<double> pitch_deg;  // camera pitch (0 level, -90 down), if known
  double roll_deg = 0.0;            // with pitch_deg
  std::optional<double> speed_mps;  // the platform's forward speed, if known
};

// How pushed frames are scheduled.
struct PushOptions {
  // false: every push() waits for the agents the schedule runs (replay, as
  // for a file). true: like a camera, a busy agent skips frames and push()
  // returns within the frame budget (docs/scheduling.md).
  bool realtime = false;
  double fps = 0.0;  // the frame rate pushes come at, for the frame budget; 0: unknown
};

// One agent on one frame: the "agents" entries of a decision line (docs/output.md).
struct AgentResult {
  std::string id;
  bool ran = false;         // its full estimation ran this frame
  bool has_result = false;  // a result exists (fresh or carried); else the fields below are empty
  double confidence = 0.0;  // what the arbiter ranked it by this frame
  std::optional<bool> obstacle;
  std::optional<double> ttc_s;       // finite time to contact, if any
  std::optional<double> distance_m;  // finite distance, if any
  std::optional<std::uint64_t> age;  // frames since the result was computed
  int period = 1;                    // frames between its full estimations now
  double cpu_ms = 0.0;
  std::string error;  // this frame's failure, if any
  bool quarantined = false;
};

// The decision on one frame: a decision line of `monocle run` (docs/output.md).
struct Decision {
  std::uint64_t frame = 0;
  double t = 0.0;                    // the frame's timestamp, seconds
  bool known = false;                // false: no agent has an estimate yet ("unknown")
  bool obstacle = false;             // false when unknown
  std::optional<std::string> agent;  // whose result was taken
  double confidence = 0.0;
  std::optional<double> ttc_s;
  std::optional<double> distance_m;
  std::uint64_t age = 0;            // frames since the chosen result was computed
  std::vector<AgentResult> agents;  // one per active agent, in ontology order
  std::string json;                 // the whole decision line, as `monocle run --out` writes it
};

// One agent's account of a run.
struct AgentSummary {
  std::string id;
  std::uint64_t runs = 0;     // full estimations
  std::uint64_t skipped = 0;  // frames without one
  std::uint64_t failures = 0;
  std::uint64_t restarts = 0;
  double cpu_ms = 0.0;
  bool quarantined = false;
};

// Capture-to-decision latency over a run, in milliseconds (docs/output.md,
// the summary's "latency_ms").
struct LatencyAccount {
  std::uint64_t decisions = 0;  // latencies measured
  double p50_ms = 0.0;
  double p95_ms = 0.0;
  double p99_ms = 0.0;
  double max_ms = 0.0;
  // The p99 of every decision but the first, which waits for every agent's
  // first call: what latency_bound_ms judges.
  double steady_p99_ms = 0.0;
};

// The run summary (docs/output.md).
struct Summary {
  std::uint64_t frames = 0;
  std::uint64_t obstacle_frames = 0;
  std::uint64_t unknown_frames = 0;
  std::uint64_t frames_skipped = 0;  // undecodable frames left out (skip_bad_frames)
  std::uint64_t frames_dropped = 0;  // left out because the run fell behind: latest frame wins
  double wall_s = 0.0;
  double cpu_s = 0.0;
  double fps = 0.0;
  // From when the source began to open to its first frame; none without one.
  std::optional<double> first_frame_ms;
  std::optional<LatencyAccount> latency;  // none when nothing was decided
  std::optional<double> frame_period_ms;  // the source's nominal period; none without a rate
  // One frame period plus the slowest agent's estimation (the p99 of its
  // process() wall times): what a live run's steady p99 should stay under
  // (docs/performance.md). None without a period or an estimation.
  std::optional<double> latency_bound_ms;
  std::string end_reason;  // "end of input", "interrupted", "--max-frames", "input failed: ..."
  bool input_failed = false;
  std::vector<AgentSummary> agents;
  std::string text;  // as `monocle run` prints it on stderr
  std::string json;  // as `monocle run --summary FILE` writes it
};

// [any thread] <prefix>/share/monocle of the install this library belongs
// to, found relative to the library (a moved prefix works): the default
// ontology, config/ontology.yaml, and the sample clip, sample/.
MONOCLE_HOST_API std::string installed_share_folder();

class MONOCLE_HOST_API Host {
 public:
  // [host thread] Reads and checks the ontology and finds the plugins it enables, as
  // `monocle check` does; opens no source and creates no agent yet. The
  // plugins are searched in --plugin-path order: options.plugin_paths, then
  // MONOCLE_PLUGIN_PATH, the user's folder and the folder installed beside
  // the library (docs/install.md). Throws Error.
  explicit Host(const Options& options);
  // [host thread] Ends a run still open (as finish() does, its summary
  // dropped) and unloads the plugins. An agent call that could not be
  // stopped keeps its plugin loaded until the process ends (docs/reliability.md).
  ~Host();
  Host(const Host&) = delete;
  Host& operator=(const Host&) = delete;
  // [host thread] A moved-from Host may only be destroyed or assigned to;
  // no stop() may run on either side during the move.
  Host(Host&& other) noexcept;
  Host& operator=(Host&& other) noexcept;

  // [host thread] The agents a run creates, in ontology order.
  [[nodiscard]] std::vector<std::string> agents() const;

  // [host thread] Pull mode: opens the source and creates the agents. Throws Error for a
  // source that does not open, a bad IMU or odometry file, or a run already
  // open (finish() it first).
  void open(const SourceOptions& source);
  // [host thread] Pull mode: decides the source's next frame; std::nullopt
  // once the run is over (end of input, max_frames, stop(), the source
  // breaking off: finish()'s summary says which). Blocks for as long as the
  // agents take (and, for a camera or with realtime, until the frame comes).
  // Throws Error when no source is open.
  std::optional<Decision> next();

  // [host thread] Push mode: creates the agents for frames of the program's own. Throws
  // Error for a run already open.
  void open_push(const PushOptions& options = {});
  // [host thread] Push mode: decides `frame` (opening a push run with the default options
  // first if none is open). std::nullopt once stop() was called. Throws Error
  // for a frame that is not well-formed, or when a pull run is open. The
  // frame's pixels are copied; the buffer is the program's again on return.
  std::optional<Decision> push(const Frame& frame);

  // [any thread] Ends the open run after its current frame, within
  // about a second even with an agent stuck; next() and push() then return
  // std::nullopt. A later open() or open_push() starts a new run.
  void stop() noexcept;

  // [host thread] Ends the open run and returns its summary; the host can open a new run
  // after it (with fresh agents). Throws Error when no run is open.
  Summary finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace monocle::host

#endif
