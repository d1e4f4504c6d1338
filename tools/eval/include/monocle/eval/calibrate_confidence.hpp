// `monocle calibrate-confidence`: runs the agents on labelled clips (an
// evaluation manifest), fits what each agent's confidence means and the
// fused arbiter's weights, and writes the calibration file the ontology
// references (docs/calibration.md).
#ifndef MONOCLE_EVAL_CALIBRATE_CONFIDENCE_HPP
#define MONOCLE_EVAL_CALIBRATE_CONFIDENCE_HPP

#include "monocle/eval/confidence_fit.hpp"
#include "monocle/ontology/confidence_calibration.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

struct CalibrateOptions {
  std::filesystem::path manifest;
  std::filesystem::path out;  // the calibration file to write
  std::filesystem::path config;
  std::vector<std::filesystem::path> plugin_paths;  // searched first (--plugin-path)
  std::optional<std::string> set;                   // only the manifest's clips of this set
  bool log_level_from_command_line = false;
  std::string command;  // as typed, recorded in the file
  FitOptions fit;
};

struct CalibrateOutcome {
  ConfidenceCalibration calibration;
  std::map<std::string, AgentFitReport> agents;  // per active agent, fitted or not
  std::vector<std::string> skipped;              // "clip: why"
};

// Runs every clip under the ontology's schedule with the most_confident
// arbiter and the confidences as stated, fits, and writes options.out
// (through a temporary file, renamed into place). Throws InputError for a
// bad manifest, labels, ontology or plugins, or when no clip could be run.
CalibrateOutcome calibrate_confidence(const CalibrateOptions& options);

}  // namespace monocle

#endif
