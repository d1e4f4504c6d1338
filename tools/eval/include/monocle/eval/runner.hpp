// `monocle eval`: runs the system, each agent alone and the all-threads
// baseline on every clip of a manifest, scores them against the labels and
// writes the report, the decisions and the pictures into one folder.
#ifndef MONOCLE_EVAL_RUNNER_HPP
#define MONOCLE_EVAL_RUNNER_HPP

#include "monocle/eval/results.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

struct EvalOptions {
  std::filesystem::path manifest;
  std::filesystem::path out_dir;
  std::filesystem::path config;
  std::vector<std::filesystem::path> plugin_paths;  // searched first (--plugin-path)
  // adaptive, all-threads, sequential, single (= only:<id> for every agent), only:<id>,
  // arbiter:<name> (adaptive with that arbiter).
  std::vector<std::string> modes{"adaptive", "single", "all-threads"};
  bool pictures = true;
  // Only the manifest's clips of this set (EvalClip::set).
  std::optional<std::string> set;
  // The caller set the log level (monocle eval --log-level); else the
  // ontology's host.log_level applies, as for `monocle run`.
  bool log_level_from_command_line = false;
  // --learned-state DIR: every session (each clip, each mode, in manifest
  // order) loads and saves the agents' learned state there, as `monocle run
  // --learned-state` does.
  std::optional<std::filesystem::path> learned_state;
};

// Expands the --modes words against the ontology's agents. Throws InputError
// for an unknown word, agent or arbiter.
std::vector<EvalMode> expand_modes(const std::vector<std::string>& words,
                                   const std::vector<std::string>& agent_ids);

// Runs everything; report.json and report.md are rewritten after each clip so
// an interrupted evaluation leaves valid files. Throws InputError for a bad
// manifest, labels file, ontology or plugins.
EvalReport run_evaluation(const EvalOptions& options);

}  // namespace monocle

#endif
