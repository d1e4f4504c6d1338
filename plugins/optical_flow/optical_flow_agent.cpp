#include "optical_flow_agent.hpp"

#include "flow_confidence.hpp"

#include <monocle/sdk/opencv.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace monocle::agents::optical_flow {
namespace {

constexpr double kNoTtc = std::numeric_limits<double>::quiet_NaN();

cv::Mat checked_gray(const monocle_frame& frame) {
  cv::Mat gray = sdk::gray_of(frame);
  if (gray.empty()) throw std::runtime_error("frame has no gray plane");
  return gray;
}

}  // namespace

OpticalFlowAgent::OpticalFlowAgent(const sdk::Host& host, const sdk::Params& params)
    : host_(host),
      settings_(read_settings(params)),
      texture_meter_(settings_.texture),
      tracker_(settings_.tracker),
      fitter_(settings_.ransac_threshold_px, settings_.min_inliers),
      centre_voter_(settings_.ttc_threshold_s, settings_.min_centre_radius_px,
                    settings_.max_ttc_s) {}

double OpticalFlowAgent::textured_share_of(const monocle_frame& frame, const cv::Mat& gray) {
  if (measured_sequence_ != frame.sequence) {
    measured_share_ = texture_meter_.textured_share(gray);
    measured_sequence_ = frame.sequence;
  }
  return measured_share_;
}

float OpticalFlowAgent::evaluate_confidence(const monocle_frame& frame) {
  const double share = textured_share_of(frame, checked_gray(frame));
  const double texture_q = texture_quality(share, settings_.confidence) *
                           forward_view_quality(frame, settings_.confidence);
  return static_cast<float>(scene_confidence(texture_q, settings_.confidence));
}

void OpticalFlowAgent::process(const monocle_frame& frame, sdk::Result& result) {
  const cv::Mat gray = checked_gray(frame);
  const double share = textured_share_of(frame, gray);
  const double texture_q = texture_quality(share, settings_.confidence) *
                           forward_view_quality(frame, settings_.confidence);
  const double dt_s = frame.timestamp_s - reference_time_s_;

  const bool can_track = tracker_.has_reference() && dt_s > 0.0 && dt_s <= settings_.max_gap_s;
  if (!can_track) {
    if (tracker_.has_reference()) {
      host_.debug("optical_flow: restarting tracking after a gap of " + std::to_string(dt_s) +
                  " s");
    }
    // Nothing to compare with yet: answer "no obstacle", as unsure as a
    // scene without texture.
    tracker_.start(gray);
    reference_time_s_ = frame.timestamp_s;
    result.set_obstacle(false);
    result.set_confidence(static_cast<float>(settings_.confidence.floor));
    result.set_ttc(kNoTtc);
    result.add_value("gradient_score", share);
    result.add_value("tracked", 0.0);
    return;
  }

  tracker_.advance(gray);
  reference_time_s_ = frame.timestamp_s;
  const ExpansionFit fit = fitter_.fit(tracker_.matched_from(), tracker_.matched_to());
  const int inliers = fit.valid ? fit.inliers : 0;
  const double tracking_q = tracking_quality(tracker_.attempted(), inliers, settings_.confidence);

  result.add_value("gradient_score", share);
  result.add_value("tracked", static_cast<double>(tracker_.matched_to().size()));
  result.add_value("attempted", static_cast<double>(tracker_.attempted()));
  result.add_value("inliers", static_cast<double>(fit.inliers));
  result.add_value("inlier_ratio", fit.inlier_ratio);
  result.add_value("tracking_quality", tracking_q);
  result.add_value("dt_s", dt_s);

  const Estimate estimate = decide(fit, dt_s, gray.size(), result);
  result.set_obstacle(estimate.known && estimate.obstacle);
  result.set_ttc(estimate.known ? estimate.ttc_s : kNoTtc);
  result.set_confidence(
      static_cast<float>(result_confidence(texture_q, tracking_q, settings_.confidence)));
  result.add_value("fast_threshold", static_cast<double>(tracker_.fast_threshold()));
}

OpticalFlowAgent::Estimate OpticalFlowAgent::decide(const ExpansionFit& fit, double dt_s,
                                                    const cv::Size& image_size,
                                                    sdk::Result& result) {
  Estimate estimate;
  if (fit.valid) {
    const double fit_ttc = ttc_from_scale(fit.scale, dt_s, settings_.max_ttc_s);
    result.add_value("scale", fit.scale);
    result.add_value("divergence_per_s", (fit.scale - 1.0) / dt_s);
    result.add_value("rotation_deg", fit.rotation_rad * 180.0 / std::numbers::pi);
    result.add_value("ttc_fit_s", fit_ttc);
    if (fit.focus_of_expansion.has_value()) {
      result.add_value("foe_x", fit.focus_of_expansion->x);
      result.add_value("foe_y", fit.focus_of_expansion->y);
    }
    if (std::isfinite(fit_ttc)) report_region(fit, image_size, result);
    if (settings_.method == TtcMethod::kRobustFit) {
      estimate = {true, fit_ttc < settings_.ttc_threshold_s, fit_ttc};
    }
  }
  if (settings_.method == TtcMethod::kPerVectorCentre) {
    const cv::Point2f centre(static_cast<float>(image_size.width) * 0.5F,
                             static_cast<float>(image_size.height) * 0.5F);
    const CentreVotes votes =
        centre_voter_.vote(tracker_.matched_from(), tracker_.matched_to(), centre, dt_s);
    result.add_value("vector_share_below", votes.share_below);
    if (votes.counted >= settings_.min_inliers) {
      estimate = {true, votes.share_below >= settings_.obstacle_vector_share, votes.median_ttc_s};
    }
  }
  return estimate;
}

void OpticalFlowAgent::report_region(const ExpansionFit& fit, const cv::Size& image_size,
                                     sdk::Result& result) {
  if (!fit.focus_of_expansion.has_value()) return;
  // The surface we are heading for is the one around the focus of expansion;
  // half the image in each direction is a deliberately coarse extent.
  const cv::Point2d foe = *fit.focus_of_expansion;
  const int half_width = image_size.width / 4;
  const int half_height = image_size.height / 4;
  if (!(std::abs(foe.x) < 1e6 && std::abs(foe.y) < 1e6)) return;
  const cv::Rect around(static_cast<int>(std::lround(foe.x)) - half_width,
                        static_cast<int>(std::lround(foe.y)) - half_height, 2 * half_width,
                        2 * half_height);
  const cv::Rect clipped = around & cv::Rect(cv::Point(0, 0), image_size);
  if (clipped.area() > 0) result.set_region(clipped.x, clipped.y, clipped.width, clipped.height);
}

}  // namespace monocle::agents::optical_flow
