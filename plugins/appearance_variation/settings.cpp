#include "settings.hpp"

#include "descriptor.hpp"

#include <stdexcept>

namespace monocle::agents::appearance_variation {

Settings read_settings(const sdk::Params& params) {
  Settings settings{
      .threshold_bits = params.number(keys::kThreshold),
      .bins = params.integer(keys::kBins),
      .central_fraction = params.number(keys::kCentralFraction),
      .working_width = params.integer(keys::kWorkingWidth),
      .blur_sigma = params.number(keys::kBlurSigma),
      .plain_share = params.number(keys::kPlainShare),
      .grid_columns = params.integer(keys::kGridColumns),
      .grid_rows = params.integer(keys::kGridRows),
      .surface_step_gray = params.number(keys::kSurfaceStep),
      .plain_gradient_gray = params.number(keys::kPlainGradient),
      .track_window_s = params.number(keys::kTrackWindow),
      .carry_forward_s = params.number(keys::kCarry),
      .softness_bits = params.number(keys::kSoftness),
      .floor_pitch_start_deg = params.number(keys::kFloorPitchStart),
      .floor_pitch_full_deg = params.number(keys::kFloorPitchFull),
  };
  if (settings.floor_pitch_full_deg < settings.floor_pitch_start_deg) {
    throw std::invalid_argument("floor_pitch_full_deg must not be below floor_pitch_start_deg");
  }
  return settings;
}

}  // namespace monocle::agents::appearance_variation
