#include "settings.hpp"

#include "descriptor.hpp"

namespace monocle::agents::floor_detection {

Settings read_settings(const sdk::Params& params) {
  return Settings{
      .active_pitch_deg = params.number(keys::kActivePitch),
      .working_width = params.integer(keys::kWorkingWidth),
      .reference_width_share = params.number(keys::kReferenceWidth),
      .reference_height_share = params.number(keys::kReferenceHeight),
      .descriptors =
          {
              .cell_size = params.integer(keys::kCellSize),
              .gray_bins = params.integer(keys::kGrayBins),
              .gradient_bins = params.integer(keys::kGradientBins),
              .flat_gradient = params.number(keys::kFlatGradient),
              .shading_sigma = params.number(keys::kShadingScale),
              .pooling = params.flag(keys::kPooling),
              .hue_bins = params.integer(keys::kHueBins),
          },
      .exemplars =
          {
              .memory_frames = params.integer(keys::kExemplarMemory),
              .min_spread = params.number(keys::kMinNoveltySpread),
              // Reference cells above the novelty threshold are not kept.
              .outlier_z = params.number(keys::kNoveltyThreshold),
          },
      .novelty_threshold = params.number(keys::kNoveltyThreshold),
      .min_obstacle_share = params.number(keys::kMinObstacleShare),
      .free_space =
          {
              .path_width_m = params.number(keys::kPathWidth),
              .max_range_m = params.number(keys::kMaxRange),
              .bins = params.integer(keys::kFreeSpaceBins),
          },
      .track_window_s = params.number(keys::kTrackWindow),
  };
}

}  // namespace monocle::agents::floor_detection
