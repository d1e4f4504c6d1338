// `monocle eval`: runs the system, each agent alone and the all-threads
// baseline on every clip of a manifest, scores them against the labels and
// writes the report, the decisions and the pictures into one folder.
#ifndef MONOCLE_CORE_EVAL_RUNNER_HPP
#define MONOCLE_CORE_EVAL_RUNNER_HPP

#include "eval_manifest.hpp"
#include "eval_metrics.hpp"
#include "ontology.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

// One way of running the host on a clip.
struct EvalMode {
  std::string name;  // adaptive | all-threads | only:<agent id>
  ScheduleKind schedule = ScheduleKind::adaptive;
  std::optional<std::string> only;  // the single agent, for only:<id>
  [[nodiscard]] bool single_agent() const noexcept { return only.has_value(); }
};

struct ModeResult {
  EvalMode mode;
  std::filesystem::path decisions;  // JSONL, relative to the output folder
  uint64_t frames = 0;
  double cpu_ms_per_frame = 0.0;        // whole process, user + system
  double agent_cpu_ms_per_frame = 0.0;  // the agents' own calls only
  double wall_s = 0.0;
  DetectionMetrics metrics;
  std::map<std::string, uint64_t> chosen;  // frames each agent's answer was taken
};

struct ClipResult {
  EvalClip clip;
  std::optional<std::string> skipped;  // why the clip was not run
  bool labelled = false;               // some frame has an obstacle label
  uint64_t labelled_frames = 0;
  std::vector<ModeResult> modes;
  std::vector<std::filesystem::path> pictures;  // relative to the output folder
};

struct EvalReport {
  std::filesystem::path manifest;
  std::filesystem::path config;
  std::vector<std::string> agent_ids;  // the ontology's active agents
  std::vector<EvalMode> modes;
  std::vector<ClipResult> clips;
};

struct EvalOptions {
  std::filesystem::path manifest;
  std::filesystem::path out_dir;
  std::filesystem::path config;
  std::optional<std::filesystem::path> plugin_path;
  // adaptive, all-threads, single (= only:<id> for every agent), only:<id>.
  std::vector<std::string> modes{"adaptive", "single", "all-threads"};
  bool pictures = true;
};

// Expands the --modes words against the ontology's agents. Throws InputError
// for an unknown word or agent.
std::vector<EvalMode> expand_modes(const std::vector<std::string>& words,
                                   const std::vector<std::string>& agent_ids);

// Runs everything; report.json and report.md are rewritten after each clip so
// an interrupted evaluation leaves valid files. Throws InputError for a bad
// manifest, labels file, ontology or plugins.
EvalReport run_evaluation(const EvalOptions& options);

}  // namespace monocle

#endif
