// What the agent learnt, as a file in the host's state folder (ABI revision
// 3, host->state_dir), so the next run starts where this one stopped.
//
// A text file: a header naming the format and its version, the feature
// signature it was learnt with, the model's statistics, the held-out errors
// and one exemplar per line. Text because it is small (a few hundred
// exemplars of some hundred numbers), diffable, and every number can be
// checked when it is read: a file that is truncated, garbled, from another
// version or learnt with other features is refused with the reason, and
// the agent starts fresh; nothing in it can crash the agent.
#ifndef MONOCLE_APPEARANCE_DISTANCE_LEARNED_STATE_HPP
#define MONOCLE_APPEARANCE_DISTANCE_LEARNED_STATE_HPP

#include "exemplar_model.hpp"

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace monocle::agents::appearance_distance {

struct LearnedState {
  std::string signature;  // AppearanceFeatures::signature() it was learnt with
  ModelSnapshot model;
  std::vector<double> held_out_errors;   // oldest first
  std::vector<double> held_out_nearest;  // the same checks' nearest-exemplar distances
};

// The file's name inside the state folder.
inline constexpr const char* kStateFileName = "appearance_distance.state";

// Writes `state` to a temporary file beside `file` and renames it over
// `file`, so a crash mid-write leaves the previous state, never half a
// file. Throws std::runtime_error naming the file when it cannot be written.
void save_learned_state(const std::filesystem::path& file, const LearnedState& state);

// Reads and checks a state file: its format, its signature against
// `signature`, its dimension against `dimension`, every number finite and
// every count consistent. Returns the state, or the reason it was refused.
[[nodiscard]] std::variant<LearnedState, std::string> load_learned_state(
    const std::filesystem::path& file, const std::string& signature, int dimension);

}  // namespace monocle::agents::appearance_distance

#endif
