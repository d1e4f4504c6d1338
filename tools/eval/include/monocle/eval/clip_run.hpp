// One labelled clip, run: what the evaluation and the confidence calibration
// share. The clip's truth (labels judged by its camera sidecar's danger
// rule), and a session of the host on it traced frame by frame.
#ifndef MONOCLE_EVAL_CLIP_RUN_HPP
#define MONOCLE_EVAL_CLIP_RUN_HPP

#include "monocle/base/json_lines_writer.hpp"
#include "monocle/eval/labels.hpp"
#include "monocle/eval/manifest.hpp"
#include "monocle/eval/trace.hpp"
#include "monocle/ontology/ontology_parse.hpp"
#include "monocle/run/session.hpp"

#include <optional>
#include <string>
#include <vector>

namespace monocle {

struct ClipTruth {
  std::vector<FrameLabel> labels;  // empty without a labels file
  CameraFile camera;               // empty without a sidecar
};

// Reads the clip's labels and camera sidecar (each only if present), the
// labels judged by the sidecar's danger rule. Throws InputError for a
// malformed file.
ClipTruth read_clip_truth(const EvalClip& clip);

// Why the clip cannot run (its source, labels, IMU or camera file is
// missing), or empty.
std::optional<std::string> missing_input(const EvalClip& clip);

// A session of `host` on `clip` with the clip's camera and danger rule:
// every decision appended to `trace` and, when `decisions` is given, written
// there. Throws InputError when the source does not decode.
RunSummary trace_clip(const PreparedHost& host, const EvalClip& clip, const ClipTruth& truth,
                      SessionOptions options, std::vector<FrameTrace>& trace,
                      JsonLinesWriter* decisions);

}  // namespace monocle

#endif
