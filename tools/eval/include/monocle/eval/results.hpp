// What an evaluation found: per clip and per way of running the host, the
// scores against the labels and what each run cost. Written by the runner,
// read by the report.
#ifndef MONOCLE_EVAL_RESULTS_HPP
#define MONOCLE_EVAL_RESULTS_HPP

#include "monocle/eval/calibration.hpp"
#include "monocle/eval/manifest.hpp"
#include "monocle/eval/metrics.hpp"
#include "monocle/ontology/ontology.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

// One way of running the host on a clip.
struct EvalMode {
  std::string name;  // adaptive | all-threads | sequential | only:<agent id> | arbiter:<name>
  ScheduleKind schedule = ScheduleKind::adaptive;
  // The single agent, for only:<id>. It runs under most_confident, so its
  // answers are its own.
  std::optional<std::string> only;
  std::optional<ArbiterKind> arbiter;  // arbiter:<name>; else the ontology's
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
  // Per agent of the run: its confidence against whether it was right.
  std::map<std::string, CalibrationMetrics> calibration;
  // The same, of the calibrated probabilities (arbiters that calibrate).
  std::map<std::string, CalibrationMetrics> calibrated;
  // The decision's confidence against whether the decision was right.
  CalibrationMetrics decision_calibration;
};

struct ClipResult {
  EvalClip clip;
  std::optional<std::string> skipped;  // why the clip was not run
  // Modes not run on this clip, and why: they decide with a confidence
  // calibration fitted on it.
  std::vector<std::string> withheld_modes;
  std::optional<std::string> withheld;
  bool labelled = false;  // some frame has an obstacle label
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

}  // namespace monocle

#endif
