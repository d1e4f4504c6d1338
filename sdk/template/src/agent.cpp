#include "agent.hpp"

#include <monocle/sdk/opencv.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace {{name}} {
namespace {

const monocle_param_decl kParams[] = {
    monocle::sdk::double_param("floor_rows_share", 0.1, 0.02, 0.5, nullptr,
                               "share of the image height at the bottom taken as the floor ahead"),
    monocle::sdk::double_param("unlike_sigmas", 4.0, 0.5, 50.0, "sigma",
                               "how far (in floor spreads) a row's gray level must be from the "
                               "floor's to count as something standing on it"),
    monocle::sdk::double_param("near_share", 0.35, 0.01, 1.0, nullptr,
                               "without a camera: obstacle when the first unlike-floor row is "
                               "within this share of the image height from the bottom"),
};

// Rows in a run that must all be unlike the floor: one noisy row is not an object.
constexpr int kUnlikeRun = 3;
// Below this floor quality the strip is too textured to be a model: no answer.
constexpr double kLeastQuality = 0.2;
// What an agent says when it has no answer to give: under 0.05 the
// calibration ignores it and no arbiter will pick it.
constexpr float kNoAnswer = 0.02F;
// How many log-units of margin from the threshold make an answer sure.
constexpr double kMarginScale = 0.3;

// The confidence rule (docs/abi.md, "What a confidence must mean"): the
// probability that the answer is right. 0.5 is a coin toss, at the decision
// threshold or on a floor the strip cannot model; it rises with the margin
// from the threshold and with how plain the floor is, up to 0.9 (the cue can
// always be fooled by an object that looks like the floor). These numbers are
// a prior shaped by hand: `monocle calibrate-confidence` measures what they
// mean on labelled clips, and the calibrated and fused arbiters use that.
float answer_confidence(double sureness, double quality) {
  return static_cast<float>(0.5 + 0.4 * std::clamp(sureness, 0.0, 1.0) * quality);
}

// A plain strip (small spread) is a good floor model; a textured one is not.
double floor_quality(double sigma) {
  const double relative = sigma / 12.0;  // 12 gray levels: quality 0.5
  return 1.0 / (1.0 + relative * relative);
}

// The central third of the columns (the path ahead, not the sides) and, of
// it, the bottom rows taken as the floor just ahead.
cv::Rect central_band(const cv::Mat& gray) {
  return {gray.cols / 3, 0, std::max(1, gray.cols / 3), gray.rows};
}
cv::Rect floor_strip(const cv::Mat& gray, double rows_share) {
  const cv::Rect band = central_band(gray);
  const int rows = std::clamp(static_cast<int>(std::lround(gray.rows * rows_share)), 2, gray.rows);
  return {band.x, gray.rows - rows, band.width, rows};
}

double degrees_to_radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

}  // namespace

const monocle_agent_descriptor kDescriptor = {
    sizeof(monocle_agent_descriptor),
    "{{name}}",
    "{{name}} (from the monocle template)",
    "0.1.0",
    "Finds the first rows above the floor strip just ahead that do not look like the floor.",
    kParams,
    sizeof(kParams) / sizeof(kParams[0]),
    0,   // reserved_r4
    0};  // reads: the gray plane only (add MONOCLE_READS_COLOUR to be given colour)

{{ClassName}}::{{ClassName}}(const monocle::sdk::Host& host, const monocle::sdk::Params& params)
    : host_(host),
      floor_rows_share_(params.number("floor_rows_share")),
      unlike_sigmas_(params.number("unlike_sigmas")),
      near_share_(params.number("near_share")) {
  host_.debug("{{name}} ready");
}

FloorScan {{ClassName}}::scan(const cv::Mat& gray) const {
  FloorScan found;
  if (gray.empty()) return found;
  const cv::Rect band = central_band(gray);
  const cv::Rect strip = floor_strip(gray, floor_rows_share_);
  cv::Scalar mean;
  cv::Scalar sigma;
  cv::meanStdDev(gray(strip), mean, sigma);
  found.floor_mean = mean[0];
  found.floor_sigma = std::max(sigma[0], 1.0);
  found.floor_quality = floor_quality(found.floor_sigma);

  cv::Mat row_means;  // one mean gray level per row of the band
  cv::reduce(gray(band), row_means, 1, cv::REDUCE_AVG, CV_64F);
  const double limit = unlike_sigmas_ * found.floor_sigma;
  int run = 0;
  for (int row = strip.y - 1; row >= 0; --row) {
    run = std::abs(row_means.at<double>(row) - found.floor_mean) > limit ? run + 1 : 0;
    if (run == kUnlikeRun) {
      found.contact_row = row + kUnlikeRun - 1;  // the lowest row of the run
      break;
    }
  }
  return found;
}

float {{ClassName}}::evaluate_confidence(const monocle_frame& frame) {
  // The strip alone (no scan): the answer can be no better than the floor model.
  const cv::Mat gray = monocle::sdk::gray_of(frame);
  if (gray.empty()) return 0.0F;
  cv::Scalar mean;
  cv::Scalar sigma;
  cv::meanStdDev(gray(floor_strip(gray, floor_rows_share_)), mean, sigma);
  const double quality = floor_quality(std::max(sigma[0], 1.0));
  // Before the scan the margin is unknown: take a middling sureness.
  return quality < kLeastQuality ? kNoAnswer : answer_confidence(0.5, quality);
}

void {{ClassName}}::process(const monocle_frame& frame, monocle::sdk::Result& result) {
  const cv::Mat gray = monocle::sdk::gray_of(frame);
  const FloorScan found = scan(gray);
  result.add_value("floor_mean", found.floor_mean);
  result.add_value("floor_sigma", found.floor_sigma);
  result.add_value("floor_quality", found.floor_quality);
  if (found.floor_quality < kLeastQuality) {
    result.set_obstacle(false);
    result.set_confidence(kNoAnswer);
    return;
  }
  if (!found.contact_row.has_value()) {
    // Floor as far as the scan saw: clear, but an object the colour of the
    // floor would look the same, so never quite sure.
    result.set_obstacle(false);
    result.set_confidence(answer_confidence(0.6, found.floor_quality));
    return;
  }
  const int row = *found.contact_row;
  result.add_value("contact_row", row);
  const cv::Rect band = central_band(gray);
  result.set_region(band.x, row, band.width, gray.rows - row);

  const monocle_camera* camera = monocle::sdk::camera_of(frame);
  const monocle_danger* danger = monocle::sdk::danger_of(frame);
  const double pitch = frame.orientation_known != 0 ? degrees_to_radians(frame.pitch_deg) : 0.0;
  double below_horizon = 0.0;
  if (camera != nullptr && camera->fy > 0.0) {
    below_horizon = -pitch + std::atan((row + 0.5 - camera->cy) / camera->fy);
  }
  if (camera != nullptr && below_horizon > 0.0) {
    // The row as a distance along the floor; the host judges it by the
    // danger rule every agent shares, we judge it the same way for the margin.
    const double metres = camera->height_m / std::tan(below_horizon);
    const double threshold =
        danger != nullptr && danger->distance_m > 0.0 ? danger->distance_m : 1.0;
    result.set_distance(metres);
    result.set_obstacle(metres < threshold);
    const double margin = std::abs(std::log(metres / threshold));
    result.set_confidence(
        answer_confidence(1.0 - std::exp(-margin / kMarginScale), found.floor_quality));
    return;
  }
  // No camera (or the row is above the horizon): judge by the image alone.
  const double share = static_cast<double>(gray.rows - row) / gray.rows;
  result.set_obstacle(share < near_share_);
  const double margin = std::abs(std::log(share / near_share_));
  result.set_confidence(
      answer_confidence(1.0 - std::exp(-margin / kMarginScale), found.floor_quality));
}

}  // namespace {{name}}
