// Typed settings of the appearance_distance agent, read once from the
// validated parameters at create(). No defaults here: the descriptor declares them.
#ifndef MONOCLE_APPEARANCE_DISTANCE_SETTINGS_HPP
#define MONOCLE_APPEARANCE_DISTANCE_SETTINGS_HPP

#include "appearance_features.hpp"

#include <monocle/sdk/agent_plugin.hpp>

#include <string>
#include <vector>

namespace monocle::agents::appearance_distance {

struct Settings {
  bool learn;
  std::vector<std::string> teachers;  // empty: any agent but this one
  double teacher_confidence;
  int min_samples;
  int memory_size;
  int neighbours;
  int hold_out_every;
  int error_window;
  double zero_confidence_error;
  double most_sure;
  double max_distance_m;
  FeatureSettings features;
};

[[nodiscard]] Settings read_settings(const sdk::Params& params);

}  // namespace monocle::agents::appearance_distance

#endif
