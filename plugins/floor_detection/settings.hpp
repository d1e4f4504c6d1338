// Typed settings of the floor_detection agent, read once from the validated
// parameters at create(). No defaults here: the descriptor declares them.
#ifndef MONOCLE_FLOOR_DETECTION_SETTINGS_HPP
#define MONOCLE_FLOOR_DETECTION_SETTINGS_HPP

#include "cell_descriptors.hpp"
#include "floor_exemplar_model.hpp"
#include "free_space_scan.hpp"

#include <monocle/sdk/agent_plugin.hpp>

namespace monocle::agents::floor_detection {

struct Settings {
  double active_pitch_deg;
  int working_width;
  double reference_width_share;
  double reference_height_share;
  DescriptorSettings descriptors;
  ExemplarModelSettings exemplars;
  double novelty_threshold;
  double min_obstacle_share;
  FreeSpaceSettings free_space;
  double track_window_s;
};

[[nodiscard]] Settings read_settings(const sdk::Params& params);

}  // namespace monocle::agents::floor_detection

#endif
