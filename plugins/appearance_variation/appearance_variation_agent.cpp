#include "appearance_variation_agent.hpp"

#include <monocle/plugins/common/orientation.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace monocle::agents::appearance_variation {

namespace {

// Confidence range of the appearance cue. Even with strong support a plain
// view may be a blank surface far away, so never above 0.9; with none,
// "no obstacle" is only weakly supported (a textured obstacle close by has a
// high entropy too), so 0.2 rather than a confident "clear".
constexpr double kMostSure = 0.9;
constexpr double kLeastSure = 0.2;
// What is left when the view is known to be a floor: the cue is not meant
// for it (a plain floor has a low entropy and is no obstacle).
constexpr double kFloorViewConfidence = 0.1;
// Share of the central region over which the area cue moves from even to
// nearly sure.
constexpr double kShareSoftness = 0.08;

}  // namespace

double plain_surface_support(const Settings& settings, double central_bits, double central_share) {
  using plugins::common::logistic;
  const double entropy_cue =
      logistic((settings.threshold_bits - central_bits) / settings.softness_bits);
  const double area_cue = logistic((central_share - settings.plain_share) / kShareSoftness);
  return std::max(entropy_cue, area_cue);
}

float appearance_confidence(const Settings& settings, double support,
                            std::optional<double> downward_pitch_deg) {
  const double scene_confidence = kLeastSure + (kMostSure - kLeastSure) * support;
  // 1 = the camera looks ahead (or we do not know), 0 = it looks at the floor.
  const double suitability =
      downward_pitch_deg.has_value()
          ? 1.0 - plugins::common::linear_ramp(*downward_pitch_deg, settings.floor_pitch_start_deg,
                                               settings.floor_pitch_full_deg)
          : 1.0;
  return static_cast<float>(kFloorViewConfidence +
                            (scene_confidence - kFloorViewConfidence) * suitability);
}

AppearanceVariationAgent::AppearanceVariationAgent(const sdk::Host& host, const sdk::Params& params)
    : host_(host),
      settings_(read_settings(params)),
      working_(settings_.working_width, settings_.blur_sigma),
      entropy_(settings_.bins),
      region_finder_(settings_.grid_columns, settings_.grid_rows, settings_.surface_step_gray) {
  host_.debug("appearance_variation: threshold " + std::to_string(settings_.threshold_bits) +
              " bits, " + std::to_string(settings_.bins) + " bins, central fraction " +
              std::to_string(settings_.central_fraction));
}

cv::Rect AppearanceVariationAgent::central_region() const {
  const cv::Size size = working_.gray().size();
  const int width =
      std::max(1, static_cast<int>(std::lround(size.width * settings_.central_fraction)));
  const int height =
      std::max(1, static_cast<int>(std::lround(size.height * settings_.central_fraction)));
  return {(size.width - width) / 2, (size.height - height) / 2, width, height};
}

bool AppearanceVariationAgent::analyse(const monocle_frame& frame) {
  if (analysed_sequence_ == frame.sequence && working_.update(frame)) return true;
  analysed_sequence_.reset();
  if (!working_.update(frame)) return false;
  const cv::Rect central = central_region();
  analysis_.whole_bits = entropy_.bits(working_.gray());
  analysis_.central_bits = entropy_.bits(working_.gray()(central));
  analysis_.area =
      region_finder_.find(working_.gray(), entropy_, settings_.threshold_bits, central);
  analysis_.low_cells = region_finder_.low_cell_count();
  const double share = analysis_.area.has_value() ? analysis_.area->central_share : 0.0;
  analysis_.support = plain_surface_support(settings_, analysis_.central_bits, share);
  analysis_.obstacle =
      analysis_.central_bits < settings_.threshold_bits || share >= settings_.plain_share;
  analysed_sequence_ = frame.sequence;
  return true;
}

// The whole analysis runs here: on a 160 px wide image it is a few hundred
// small histograms, cheap enough for every frame, and process() reuses it.
float AppearanceVariationAgent::evaluate_confidence(const monocle_frame& frame) {
  if (!analyse(frame)) return 0.0F;
  return appearance_confidence(settings_, analysis_.support,
                               plugins::common::downward_pitch_deg(frame));
}

void AppearanceVariationAgent::process(const monocle_frame& frame, sdk::Result& result) {
  if (!analyse(frame)) {
    result.set_confidence(0.0F);
    return;
  }
  result.set_obstacle(analysis_.obstacle);
  result.set_confidence(appearance_confidence(settings_, analysis_.support,
                                              plugins::common::downward_pitch_deg(frame)));
  if (analysis_.obstacle) {
    // Where the plain surface is; the central region itself when no cell is
    // plain on its own but the region is as a whole.
    const cv::Rect box =
        working_.to_source(analysis_.area.has_value() ? analysis_.area->box : central_region());
    result.set_region(box.x, box.y, box.width, box.height);
  }
  result.add_value("entropy_whole_bits", analysis_.whole_bits);
  result.add_value("entropy_central_bits", analysis_.central_bits);
  result.add_value("threshold_bits", settings_.threshold_bits);
  result.add_value("plain_central_share",
                   analysis_.area.has_value() ? analysis_.area->central_share : 0.0);
  result.add_value("low_cells", analysis_.low_cells);
  result.add_value("region_cells", analysis_.area.has_value() ? analysis_.area->cells : 0);
  result.add_value("support", analysis_.support);
}

}  // namespace monocle::agents::appearance_variation
