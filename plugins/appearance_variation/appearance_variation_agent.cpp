#include "appearance_variation_agent.hpp"

#include <monocle/plugins/common/floor_geometry.hpp>
#include <monocle/plugins/common/orientation.hpp>
#include <monocle/sdk/opencv.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace monocle::agents::appearance_variation {

namespace {

using plugins::common::DangerRule;

// "Clear" from a varied view is weak evidence (a textured obstacle close by
// is varied too): the answer of a view with no plain surface ahead.
constexpr double kVariedViewConfidence = 0.2;
// The proxy answer (plain view, distance unknown) moves between these.
constexpr double kProxyLeast = 0.1;
constexpr double kProxyMost = 0.3;
// What is left when the view is known to be a floor: the cue is not meant
// for it (a plain floor has a low entropy and is no obstacle).
constexpr double kFloorViewConfidence = 0.1;
// Share of the central region over which the area cue moves from even to
// nearly sure.
constexpr double kShareSoftness = 0.08;
// Confidence range per estimate source, from "at the threshold" to "far
// from it": a contact in view is a measurement, a contact carried forward
// or a growth rate are inferences.
constexpr double kContactLeast = 0.55;
constexpr double kContactMost = 0.9;
constexpr double kCarriedLeast = 0.45;
constexpr double kCarriedMost = 0.65;
constexpr double kGrowthLeast = 0.3;
constexpr double kGrowthMost = 0.5;
// |ln(value / threshold)| at which an answer is as sure as its source allows
// (0.3: 35 % beyond the threshold).
constexpr double kSureLogMargin = 0.3;

double log_margin(double value, double threshold) {
  if (!std::isfinite(value)) return std::numeric_limits<double>::infinity();
  return std::fabs(std::log(std::max(value, 1e-3) / threshold));
}

// How far the estimate lies from the rule's thresholds, in |ln| units: for
// an obstacle, the margin of the rule that fired most clearly; for a clear
// answer, the smallest margin of the rules that could fire.
double danger_margin(const SurfaceEstimate& estimate, const DangerRule& rule, bool obstacle) {
  const bool ttc_rule = rule.ttc_s > 0.0 && estimate.ttc_s.has_value();
  const double distance = estimate.distance_m.has_value()
                              ? log_margin(*estimate.distance_m, rule.distance_m)
                              : std::numeric_limits<double>::infinity();
  const double ttc =
      ttc_rule ? log_margin(*estimate.ttc_s, rule.ttc_s) : std::numeric_limits<double>::infinity();
  if (!obstacle) return std::min(distance, ttc);
  const bool near = estimate.distance_m.has_value() && *estimate.distance_m < rule.distance_m;
  const bool soon = ttc_rule && *estimate.ttc_s < rule.ttc_s;
  return std::max(near ? distance : 0.0, soon ? ttc : 0.0);
}

}  // namespace

double plain_surface_support(const Settings& settings, double central_bits, double central_share) {
  using plugins::common::logistic;
  const double entropy_cue =
      logistic((settings.threshold_bits - central_bits) / settings.softness_bits);
  const double area_cue = logistic((central_share - settings.plain_share) / kShareSoftness);
  return std::max(entropy_cue, area_cue);
}

double proxy_confidence(double support) {
  return kProxyLeast + (kProxyMost - kProxyLeast) * support;
}

double estimate_confidence(const SurfaceEstimate& estimate, const DangerRule& rule, bool obstacle) {
  const double sureness =
      std::clamp(danger_margin(estimate, rule, obstacle) / kSureLogMargin, 0.0, 1.0);
  switch (estimate.source) {
    case EstimateSource::kContact:
      return kContactLeast + (kContactMost - kContactLeast) * sureness;
    case EstimateSource::kExtrapolated:
      return kCarriedLeast + (kCarriedMost - kCarriedLeast) * sureness;
    case EstimateSource::kGrowth:
      return kGrowthLeast + (kGrowthMost - kGrowthLeast) * sureness;
    case EstimateSource::kNone:
      break;
  }
  return kProxyLeast;
}

float appearance_confidence(const Settings& settings, double scene_confidence,
                            std::optional<double> downward_pitch_deg) {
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
      region_finder_(settings_.grid_columns, settings_.grid_rows, settings_.bins,
                     PlainCellRule{.entropy_threshold_bits = settings_.threshold_bits,
                                   .gradient_threshold_gray = settings_.plain_gradient_gray,
                                   .surface_step_gray = settings_.surface_step_gray}),
      track_(settings_.track_window_s, settings_.carry_forward_s) {
  host_.debug("appearance_variation: threshold " + std::to_string(settings_.threshold_bits) +
              " bits, " + std::to_string(settings_.bins) + " bins, plain gradient " +
              std::to_string(settings_.plain_gradient_gray) + " gray/px");
}

cv::Rect AppearanceVariationAgent::central_region() const {
  const cv::Size size = working_.gray().size();
  const int width =
      std::max(1, static_cast<int>(std::lround(size.width * settings_.central_fraction)));
  const int height =
      std::max(1, static_cast<int>(std::lround(size.height * settings_.central_fraction)));
  return {(size.width - width) / 2, (size.height - height) / 2, width, height};
}

void AppearanceVariationAgent::judge_with_camera(const monocle_frame& frame,
                                                 const plugins::common::FloorCamera& camera) {
  const DangerRule rule = plugins::common::danger_rule_of(frame);
  const double down_deg = plugins::common::downward_pitch_deg(frame).value_or(0.0);
  if (down_deg >= settings_.floor_pitch_full_deg) {
    // The view is the floor: a plain surface there is the floor itself.
    track_.reset();
    analysis_.obstacle = false;
    analysis_.scene_confidence = kFloorViewConfidence;
    return;
  }
  if (!analysis_.plain_ahead) {
    // No plain surface in the way: this agent sees nothing to be near.
    track_.reset();
    analysis_.obstacle = false;
    analysis_.scene_confidence = kVariedViewConfidence;
    return;
  }
  analysis_.contact =
      find_floor_contact(region_finder_, sdk::gray_of(frame), camera, contact_scratch_);
  SurfaceObservation observation;
  observation.contact_distance_m = analysis_.contact->distance_m;
  observation.moving_distance_m = analysis_.contact->seen_distance_m;
  if (!analysis_.contact->distance_m.has_value()) {
    observation.bound_m = analysis_.contact->bottom_bound_m;
  }
  // The apparent size counts only when the surface is seen whole.
  const cv::Rect& cells = analysis_.area->cell_box;
  const bool cut = cells.x == 0 || cells.y == 0 ||
                   cells.x + cells.width == region_finder_.columns() ||
                   cells.y + cells.height == region_finder_.rows();
  if (!cut) observation.size_px = std::sqrt(static_cast<double>(analysis_.area->cells));
  observation.speed_mps = sdk::speed_of(frame);
  analysis_.estimate = track_.observe(frame.timestamp_s, observation);

  // Contact out of view and nothing carried: the surface is nearer than the
  // floor at the bottom row, which settles it when that is already near.
  // Not when the camera looks down, where a plain surface filling the bottom
  // of the view is more likely the floor.
  if (analysis_.estimate.source == EstimateSource::kNone && observation.bound_m.has_value() &&
      *observation.bound_m < rule.distance_m && down_deg < settings_.floor_pitch_start_deg) {
    analysis_.estimate.distance_m = *observation.bound_m;
    analysis_.estimate.source = EstimateSource::kExtrapolated;
    // Plain also above the horizon: not the floor but an upright surface,
    // so "nearer than the bound" is as good as a measurement.
    const cv::Rect box = working_.to_source(analysis_.area->box);
    analysis_.upright_within_bound =
        box.y < plugins::common::horizon_row(camera, sdk::gray_of(frame).cols / 2.0);
  }
  if (analysis_.estimate.source == EstimateSource::kNone) {
    // A plain surface ahead, distance unknown: the proxy answer, said weakly.
    analysis_.obstacle = true;
    analysis_.scene_confidence = proxy_confidence(analysis_.support);
    return;
  }
  analysis_.obstacle =
      plugins::common::is_dangerous(rule, analysis_.estimate.distance_m, analysis_.estimate.ttc_s);
  // A distance that is only the bottom row's bound is an inference, however
  // the track got it: as sure as a distance carried forward.
  SurfaceEstimate judged = analysis_.estimate;
  if (judged.source == EstimateSource::kContact && analysis_.contact->bounded) {
    judged.source = EstimateSource::kExtrapolated;
  }
  if (analysis_.upright_within_bound) judged.source = EstimateSource::kContact;
  analysis_.scene_confidence = estimate_confidence(judged, rule, analysis_.obstacle);
}

bool AppearanceVariationAgent::analyse(const monocle_frame& frame) {
  if (analysed_sequence_ == frame.sequence && working_.update(frame)) return true;
  analysed_sequence_.reset();
  if (!working_.update(frame)) return false;
  const cv::Rect central = central_region();
  analysis_ = Analysis{};
  analysis_.whole_bits = entropy_.bits(working_.gray());
  analysis_.central_bits = entropy_.bits(working_.gray()(central));
  analysis_.area = region_finder_.find(working_.gray(), central);
  analysis_.low_cells = region_finder_.low_cell_count();
  const double share = analysis_.area.has_value() ? analysis_.area->central_share : 0.0;
  analysis_.support = plain_surface_support(settings_, analysis_.central_bits, share);
  analysis_.plain_ahead = share >= settings_.plain_share;
  const std::optional<plugins::common::FloorCamera> camera =
      plugins::common::floor_camera_of(frame);
  analysis_.has_camera = camera.has_value();
  if (camera.has_value()) {
    judge_with_camera(frame, *camera);
  } else {
    // No camera, no distance: the paper's proxy (a plain view ahead is a
    // close obstacle), with a confidence that says how little that means.
    analysis_.obstacle = analysis_.central_bits < settings_.threshold_bits || analysis_.plain_ahead;
    analysis_.scene_confidence =
        analysis_.obstacle ? proxy_confidence(analysis_.support) : kVariedViewConfidence;
  }
  analysed_sequence_ = frame.sequence;
  return true;
}

// The whole analysis runs here: on a 160 px wide image it is a few hundred
// small histograms, cheap enough for every frame, and process() reuses it.
// Running it every frame also keeps the surface track's history complete.
float AppearanceVariationAgent::evaluate_confidence(const monocle_frame& frame) {
  if (!analyse(frame)) return 0.0F;
  return appearance_confidence(settings_, analysis_.scene_confidence,
                               plugins::common::downward_pitch_deg(frame));
}

void AppearanceVariationAgent::process(const monocle_frame& frame, sdk::Result& result) {
  if (!analyse(frame)) {
    result.set_confidence(0.0F);
    return;
  }
  result.set_obstacle(analysis_.obstacle);
  result.set_confidence(appearance_confidence(settings_, analysis_.scene_confidence,
                                              plugins::common::downward_pitch_deg(frame)));
  const SurfaceEstimate& estimate = analysis_.estimate;
  if (estimate.distance_m.has_value()) {
    // Far away (contact at the horizon) is an answer too, but not a number.
    if (std::isfinite(*estimate.distance_m)) result.set_distance(*estimate.distance_m);
  }
  if (estimate.ttc_s.has_value()) result.set_ttc(*estimate.ttc_s);
  if (analysis_.plain_ahead || analysis_.obstacle) {
    // Where the plain surface is; the central region itself when no cell is
    // plain on its own but the region is as a whole.
    const cv::Rect box =
        working_.to_source(analysis_.plain_ahead && analysis_.area.has_value() ? analysis_.area->box
                                                                               : central_region());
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
  result.add_value("has_camera", analysis_.has_camera ? 1.0 : 0.0);
  result.add_value("estimate_source", static_cast<double>(estimate.source));
  if (analysis_.contact.has_value()) {
    const FloorContact& contact = *analysis_.contact;
    result.add_value("contact_columns", contact.visible_columns);
    result.add_value("surface_columns", contact.central_columns);
    result.add_value("bottom_bound_m", contact.bottom_bound_m);
    result.add_value("contact_row_px", contact.contact_row_px);
    result.add_value("closing_speed_mps", estimate.closing_speed_mps);
    result.add_value("foot_bounded", contact.bounded ? 1.0 : 0.0);
  }
}

}  // namespace monocle::agents::appearance_variation
