// The list of clips an evaluation runs on (eval/*.yaml).
#ifndef MONOCLE_EVAL_MANIFEST_HPP
#define MONOCLE_EVAL_MANIFEST_HPP

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

struct EvalClip {
  std::string name;
  std::filesystem::path source;  // video file or folder of frames
  std::optional<double> fps;
  std::optional<std::filesystem::path> labels;
  std::optional<std::filesystem::path> imu;
  std::optional<float> pitch_deg;
  // The clip's camera sidecar (camera.yaml: height, field of view, mounting
  // pitch/roll and the danger rule its labels use; docs/evaluation.md).
  // Read here as a path only; the runner loads it and runs the clip with it.
  std::optional<std::filesystem::path> camera;
  // The named set the clip belongs to ("train", "report", ...): calibration
  // fits on one set and the evaluation scores another (--set), so no clip is
  // scored by a calibration fitted on it.
  std::optional<std::string> set;
  int line = 0;  // where the clip starts in the manifest
};

struct EvalManifest {
  std::filesystem::path file;
  std::vector<EvalClip> clips;
};

// Reads `file`. Relative paths resolve against the manifest's folder. Throws
// InputError listing every problem with file:line:column (unknown keys,
// missing name/source, duplicate names, bad fps or pitch, imu and pitch both).
// Paths are not checked for existence here: a missing source is a skipped
// clip, not a broken manifest.
EvalManifest read_manifest(const std::filesystem::path& file);

// Same, from the manifest's text; `file` names it in diagnostics and its
// folder is what relative paths (and included manifests) resolve against.
EvalManifest parse_manifest(const std::string& text, const std::filesystem::path& file);

// Keeps the clips of set `set` only. Throws InputError naming the sets the
// manifest has when none of its clips is in `set`.
void keep_set(EvalManifest& manifest, const std::string& set);

}  // namespace monocle

#endif
