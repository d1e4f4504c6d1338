// Ground truth of one clip: labels.csv (frame,obstacle,distance_m,ttc_s).
#ifndef MONOCLE_EVAL_LABELS_HPP
#define MONOCLE_EVAL_LABELS_HPP

#include "monocle/ontology/ontology.hpp"

#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

namespace monocle {

struct FrameLabel {
  std::optional<bool> obstacle;      // empty = the clip defines no answer for this frame
  std::optional<double> distance_m;  // nearest obstacle in the central region
  std::optional<double> ttc_s;       // +inf = not approaching; empty = unknown
};

// Labels indexed by frame number (rows may come in any order; missing frames
// stay unlabelled). Throws InputError naming file:line for a bad header, a
// malformed number, a negative or repeated frame.
std::vector<FrameLabel> read_labels(const std::filesystem::path& file);

// Same, from the file's text; `file` names it in diagnostics.
std::vector<FrameLabel> parse_labels(std::string_view content, const std::filesystem::path& file);

// Scores by the question asked: each frame with a labelled distance or TTC
// gets obstacle = distance < danger.distance_m or TTC < danger.ttc_s (no TTC
// rule when ttc_s is 0), the rule the system runs with; frames with neither
// keep their column. So raising a threshold in the clip's sidecar moves the
// truth with it and cannot buy recall. Returns how many frames changed.
size_t judge_by_danger_rule(std::vector<FrameLabel>& labels, const DangerSettings& danger);

}  // namespace monocle

#endif
