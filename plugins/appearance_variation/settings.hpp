// Typed settings of the appearance_variation agent, read once from the
// validated parameters at create(). No defaults here: the descriptor declares them.
#ifndef MONOCLE_APPEARANCE_VARIATION_SETTINGS_HPP
#define MONOCLE_APPEARANCE_VARIATION_SETTINGS_HPP

#include <monocle/sdk/agent_plugin.hpp>

namespace monocle::agents::appearance_variation {

struct Settings {
  double threshold_bits;
  int bins;
  double central_fraction;
  int working_width;
  double blur_sigma;
  double plain_share;
  int grid_columns;
  int grid_rows;
  double surface_step_gray;
  double plain_gradient_gray;
  double track_window_s;
  double carry_forward_s;
  double softness_bits;
  double floor_pitch_start_deg;
  double floor_pitch_full_deg;
};

// Throws std::invalid_argument for combinations the per-value ranges cannot
// express (a floor pitch range that ends before it starts).
[[nodiscard]] Settings read_settings(const sdk::Params& params);

}  // namespace monocle::agents::appearance_variation

#endif
