#include "optical_flow_agent.hpp"

#include "flow_confidence.hpp"

#include <monocle/plugins/common/danger_rule.hpp>
#include <monocle/plugins/common/floor_geometry.hpp>
#include <monocle/sdk/opencv.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace monocle::agents::optical_flow {
namespace {

constexpr double kNoTtc = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Without an estimate the answer is a guess: it must never win a decision by
// default, so it says (almost) nothing about its chances of being right.
constexpr float kNoEstimateConfidence = 0.0F;
// The region reported for the whole-frame fit: the surface we are heading for
// is the one around the focus of expansion, half the image in each direction.
constexpr int kWholeFrameRegionFraction = 4;
// A floor speed within this many standard errors of zero counts as stopped.
constexpr double kStillStandardErrors = 3.0;

cv::Mat checked_gray(const monocle_frame& frame) {
  cv::Mat gray = sdk::gray_of(frame);
  if (gray.empty()) throw std::runtime_error("frame has no gray plane");
  return gray;
}

bool in_reach(const cv::Point2d& point) {
  return std::abs(point.x) < 1e6 && std::abs(point.y) < 1e6;
}

std::optional<cv::Rect> around_focus(const cv::Point2d& foe, const cv::Size& image_size) {
  if (!in_reach(foe)) return std::nullopt;
  const int half_width = image_size.width / kWholeFrameRegionFraction;
  const int half_height = image_size.height / kWholeFrameRegionFraction;
  const cv::Rect around(static_cast<int>(std::lround(foe.x)) - half_width,
                        static_cast<int>(std::lround(foe.y)) - half_height, 2 * half_width,
                        2 * half_height);
  const cv::Rect clipped = around & cv::Rect(cv::Point(0, 0), image_size);
  if (clipped.area() <= 0) return std::nullopt;
  return clipped;
}

// The forward speed that turns a TTC into metres: the frame's measured speed
// (odometry, --speed) when there is one, else the floor speed when enough
// floor points support it and the camera is moving at all.
struct PathSpeed {
  std::optional<double> speed_mps;
  double support = 0.0;  // 1: measured; a floor speed's share of full support
};

PathSpeed path_speed_of(const monocle_frame& frame, const FloorSpeed& floor,
                        const Settings& settings) {
  const double measured = sdk::speed_of(frame);
  if (measured >= 0.0) return {measured, 1.0};
  if (!floor.known || floor.floor_points < settings.floor.speed.min_points) return {};
  const double support = std::min(
      1.0, static_cast<double>(floor.floor_points) / settings.confidence.floor_full_support_points);
  // Stopped, or a speed tracking noise cannot tell from standing still.
  const double moving_from = std::max(settings.floor.min_moving_speed_mps,
                                      kStillStandardErrors * floor.standard_error_mps);
  if (floor.speed_mps < moving_from) return {std::nullopt, support};
  return {floor.speed_mps, support};
}

// Metres to contact along the path: the TTC is the time left at the current
// speed, so distance = speed x TTC. None when stopped or not closing.
std::optional<double> distance_of(const PathSpeed& speed, double ttc_s) {
  if (!speed.speed_mps.has_value() || !(*speed.speed_mps > 0.0) || !std::isfinite(ttc_s)) {
    return std::nullopt;
  }
  return *speed.speed_mps * ttc_s;
}

// A stated distance founds the answer better than a TTC alone (which says
// when, not how near): confidence closes part of its gap to the ceiling, in
// proportion to how well the speed behind the distance is supported.
double grounded_confidence(double confidence, const PathSpeed& speed,
                           const std::optional<double>& distance, const Settings& settings) {
  if (!distance.has_value()) return confidence;
  const double gap = std::max(0.0, settings.confidence.ceiling - confidence);
  return confidence +
         gap * settings.confidence.distance_confidence_gain * std::clamp(speed.support, 0.0, 1.0);
}

}  // namespace

OpticalFlowAgent::OpticalFlowAgent(const sdk::Host& host, const sdk::Params& params)
    : host_(host),
      settings_(read_settings(params)),
      texture_meter_(settings_.texture),
      tracking_(settings_.track_width_px),
      tracker_(settings_.tracker),
      fitter_(settings_.ransac_threshold_px, settings_.min_inliers),
      region_finder_(RegionSettings{
          .max_regions = settings_.max_regions,
          .min_region_points = settings_.min_region_points,
          .ransac_threshold_px = settings_.ransac_threshold_px,
          .max_ttc_s = settings_.max_ttc_s,
      }),
      centre_voter_(settings_.min_centre_radius_px, settings_.max_ttc_s),
      anchors_(settings_.baseline_s, settings_.min_inliers),
      floor_speed_(settings_.floor.speed) {}

double OpticalFlowAgent::textured_share_of(const monocle_frame& frame) {
  if (measured_sequence_ != frame.sequence) {
    measured_share_ = texture_meter_.textured_share(frame);
    measured_sequence_ = frame.sequence;
  }
  return measured_share_;
}

float OpticalFlowAgent::evaluate_confidence(const monocle_frame& frame) {
  (void)checked_gray(frame);  // refuses a frame without a usable gray plane
  const double share = textured_share_of(frame);
  const double texture_q = texture_quality(share, settings_.confidence) *
                           forward_view_quality(frame, settings_.confidence);
  return static_cast<float>(scene_confidence(texture_q, settings_.confidence));
}

void OpticalFlowAgent::process(const monocle_frame& frame, sdk::Result& result) {
  const cv::Mat& gray = tracking_.update(checked_gray(frame));
  const double share = textured_share_of(frame);
  const double texture_q = texture_quality(share, settings_.confidence) *
                           forward_view_quality(frame, settings_.confidence);
  const double dt_s = frame.timestamp_s - reference_time_s_;
  result.add_value("gradient_score", share);

  const bool can_track = tracker_.has_reference() && dt_s > 0.0 && dt_s <= settings_.max_gap_s;
  if (!can_track) {
    if (tracker_.has_reference()) {
      host_.debug("optical_flow: restarting tracking after a gap of " + std::to_string(dt_s) +
                  " s");
    }
    // Nothing to compare with yet: no estimate.
    tracker_.start(gray);
    anchors_.restart(tracker_, frame.timestamp_s);
    floor_speed_.reset();
    reference_time_s_ = frame.timestamp_s;
    result.set_obstacle(false);
    result.set_confidence(kNoEstimateConfidence);
    result.set_ttc(kNoTtc);
    result.add_value("tracked", 0.0);
    return;
  }

  tracker_.advance(gray);
  reference_time_s_ = frame.timestamp_s;
  const double baseline_s = anchors_.pairs(tracker_, frame.timestamp_s, dt_s, pair_from_, pair_to_);
  result.add_value("tracked", static_cast<double>(tracker_.matched_to().size()));
  result.add_value("dt_s", dt_s);
  result.add_value("baseline_s", baseline_s);
  const FloorSpeed floor_speed = floor_speed_of(frame, baseline_s, result);

  const plugins::common::DangerRule rule = plugins::common::danger_rule_of(frame);
  const Estimate estimate = settings_.method == TtcMethod::kPerObject
                                ? per_object(baseline_s, gray.size(), result)
                                : whole_frame(baseline_s, gray.size(), rule.ttc_s, result);
  // The share of measured pairs that agree, carried over to every point
  // tracked this frame (points too new for an anchor count as the rest do).
  const double agreeing_share = pair_to_.empty() ? 0.0
                                                 : static_cast<double>(estimate.supporting_points) /
                                                       static_cast<double>(pair_to_.size());
  const auto agreeing_points = static_cast<int>(
      std::lround(agreeing_share * static_cast<double>(tracker_.matched_to().size())));
  const double tracking_q =
      tracking_quality(tracker_.attempted(), agreeing_points, settings_.confidence);
  result.add_value("tracking_quality", tracking_q);
  if (!estimate.known) {
    result.set_obstacle(false);
    result.set_ttc(kNoTtc);
    result.set_confidence(kNoEstimateConfidence);
    return;
  }

  const PathSpeed speed = path_speed_of(frame, floor_speed, settings_);
  const std::optional<double> distance = distance_of(speed, estimate.ttc_s);
  if (distance.has_value()) result.set_distance(*distance);
  const bool by_vectors = estimate.vector_vote.value_or(false);
  result.set_obstacle(by_vectors || plugins::common::is_dangerous(rule, distance, estimate.ttc_s));
  result.set_ttc(estimate.ttc_s);
  if (estimate.region.has_value()) {
    const cv::Rect box = tracking_.to_frame(*estimate.region);
    result.set_region(box.x, box.y, box.width, box.height);
  }
  if (estimate.focus_of_expansion.has_value() && in_reach(*estimate.focus_of_expansion)) {
    const cv::Point2d focus = tracking_.to_frame(*estimate.focus_of_expansion);
    result.set_focus_of_expansion(static_cast<float>(focus.x), static_cast<float>(focus.y));
  }
  result.set_confidence(static_cast<float>(grounded_confidence(
      result_confidence(texture_q, tracking_q, settings_.confidence), speed, distance, settings_)));
}

FloorSpeed OpticalFlowAgent::floor_speed_of(const monocle_frame& frame, double baseline_s,
                                            sdk::Result& result) {
  const std::optional<plugins::common::FloorCamera> camera =
      plugins::common::floor_camera_of(frame);
  if (!camera.has_value()) return {};
  const FloorSpeed speed = floor_speed_.update(tracking_.in_tracking_pixels(*camera), pair_from_,
                                               pair_to_, baseline_s, frame.timestamp_s);
  result.add_value("floor_speed_mps", speed.known ? speed.speed_mps : kNoTtc);
  result.add_value("floor_points", static_cast<double>(speed.floor_points));
  return speed;
}

OpticalFlowAgent::Estimate OpticalFlowAgent::per_object(double dt_s, const cv::Size& image_size,
                                                        sdk::Result& result) {
  const std::vector<ExpandingRegion>& regions = region_finder_.find(
      pair_from_, pair_to_, dt_s, image_size, tracker_.point_spacing_px(image_size));
  result.add_value("regions", static_cast<double>(regions.size()));
  result.add_value("inliers", static_cast<double>(region_finder_.explained()));
  Estimate estimate;
  // The dominant motion must be supported like a whole-frame fit; fewer
  // agreeing points than that is no estimate.
  if (regions.empty() || regions.front().members < settings_.min_inliers) return estimate;
  estimate.known = true;
  estimate.supporting_points = region_finder_.explained();
  // The dominant motion's roll, as the whole-frame fit reports it.
  result.add_value("rotation_deg_per_s",
                   regions.front().rotation_rad * 180.0 / std::numbers::pi / dt_s);
  const ExpandingRegion* nearest = nearest_on_path(regions);
  if (nearest == nullptr) {
    // Nothing on the path expands about a point of itself: nothing is closing.
    estimate.ttc_s = kInfinity;
    return estimate;
  }
  estimate.ttc_s = nearest->ttc_s;
  estimate.focus_of_expansion = nearest->focus_of_expansion;
  if (std::isfinite(nearest->ttc_s)) estimate.region = nearest->box;
  result.add_value("region_points", static_cast<double>(nearest->members));
  result.add_value("scale", nearest->scale);
  result.add_value("divergence_per_s", (nearest->scale - 1.0) / dt_s);
  result.add_value("ttc_fit_s", nearest->ttc_s);
  if (nearest->focus_of_expansion.has_value()) {
    add_focus_values(*nearest->focus_of_expansion, result);
  }
  return estimate;
}

OpticalFlowAgent::Estimate OpticalFlowAgent::whole_frame(double dt_s, const cv::Size& image_size,
                                                         double ttc_rule_s, sdk::Result& result) {
  const ExpansionFit fit = fitter_.fit(pair_from_, pair_to_);
  result.add_value("inliers", static_cast<double>(fit.inliers));
  result.add_value("inlier_ratio", fit.inlier_ratio);
  Estimate estimate;
  estimate.supporting_points = fit.valid ? fit.inliers : 0;
  if (fit.valid) {
    const double fit_ttc = ttc_from_scale(fit.scale, dt_s, settings_.max_ttc_s);
    result.add_value("scale", fit.scale);
    result.add_value("divergence_per_s", (fit.scale - 1.0) / dt_s);
    result.add_value("rotation_deg_per_s", fit.rotation_rad * 180.0 / std::numbers::pi / dt_s);
    result.add_value("ttc_fit_s", fit_ttc);
    if (fit.focus_of_expansion.has_value()) {
      add_focus_values(*fit.focus_of_expansion, result);
      estimate.focus_of_expansion = fit.focus_of_expansion;
      if (std::isfinite(fit_ttc))
        estimate.region = around_focus(*fit.focus_of_expansion, image_size);
    }
    if (settings_.method == TtcMethod::kRobustFit) {
      estimate.known = true;
      estimate.ttc_s = fit_ttc;
    }
  }
  if (settings_.method == TtcMethod::kPerVectorCentre) {
    const cv::Point2f centre(static_cast<float>(image_size.width) * 0.5F,
                             static_cast<float>(image_size.height) * 0.5F);
    const CentreVotes votes = centre_voter_.vote(pair_from_, pair_to_, centre, dt_s, ttc_rule_s);
    result.add_value("vector_share_below", votes.share_below);
    estimate.known = votes.counted >= settings_.min_inliers;
    estimate.ttc_s = votes.median_ttc_s;
    // No TTC rule (ttc_s 0): no vector is under it, the vote says nothing.
    estimate.vector_vote = ttc_rule_s > 0.0 && votes.share_below >= settings_.obstacle_vector_share;
  }
  return estimate;
}

void OpticalFlowAgent::add_focus_values(const cv::Point2d& focus, sdk::Result& result) const {
  const cv::Point2d in_frame = tracking_.to_frame(focus);
  result.add_value("foe_x", in_frame.x);
  result.add_value("foe_y", in_frame.y);
}

}  // namespace monocle::agents::optical_flow
