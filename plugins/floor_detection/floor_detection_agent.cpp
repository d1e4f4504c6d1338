#include "floor_detection_agent.hpp"

#include <monocle/plugins/common/orientation.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace monocle::agents::floor_detection {

namespace {

// Even straight down, the floor model can be wrong (the reference strip may
// hold the obstacle itself), so the pitch alone never promises more.
constexpr double kMostSure = 0.95;

}  // namespace

double floor_view_confidence(const Settings& settings, std::optional<double> downward_pitch_deg) {
  if (!downward_pitch_deg.has_value()) return 0.0;
  // Ease-out ramp from the activation pitch to straight down: rises fast
  // once the floor fills the view, saturates towards -90.
  const double ramp =
      plugins::common::linear_ramp(*downward_pitch_deg, settings.active_pitch_deg, 90.0);
  return kMostSure * (1.0 - (1.0 - ramp) * (1.0 - ramp));
}

double path_weight(cv::Point2d centre, cv::Size grid) {
  const double half_width = grid.width / 2.0;
  const double lateral = std::min(1.0, std::fabs(centre.x - half_width) / half_width);
  const double nearness = std::clamp(centre.y / grid.height, 0.0, 1.0);
  return (1.0 - lateral * lateral) * (0.5 + 0.5 * nearness);
}

double floor_distance_m(double row, double image_height, double downward_pitch_deg,
                        double camera_height_m, double vertical_fov_deg) {
  constexpr double kDegree = std::numbers::pi / 180.0;
  const double focal = 0.5 * image_height / std::tan(0.5 * vertical_fov_deg * kDegree);
  // Angle of the ray below the horizon: the pitch plus the row's offset
  // below the optical axis.
  const double below_horizon =
      downward_pitch_deg * kDegree + std::atan((row - 0.5 * image_height) / focal);
  if (below_horizon <= 0.0) return std::numeric_limits<double>::infinity();
  if (below_horizon >= 0.5 * std::numbers::pi) return 0.0;
  return camera_height_m / std::tan(below_horizon);
}

FloorDetectionAgent::FloorDetectionAgent(const sdk::Host& host, const sdk::Params& params)
    : host_(host),
      settings_(read_settings(params)),
      working_(settings_.working_width, 0.0),
      descriptors_(settings_.descriptors),
      model_(settings_.exemplars) {}

cv::Rect FloorDetectionAgent::reference_cells(const cv::Size& grid) const {
  const int width = std::clamp(
      static_cast<int>(std::lround(grid.width * settings_.reference_width_share)), 1, grid.width);
  const int height =
      std::clamp(static_cast<int>(std::lround(grid.height * settings_.reference_height_share)), 1,
                 grid.height);
  return {(grid.width - width) / 2, grid.height - height, width, height};
}

int FloorDetectionAgent::blob_in_the_way(int blobs, bool near_only) const {
  int best = 0;
  double best_score = 0.0;
  for (int label = 1; label < blobs; ++label) {
    const int area = stats_.at<int>(label, cv::CC_STAT_AREA);
    if (near_only && !is_near(distances_[static_cast<size_t>(label)])) continue;
    const cv::Point2d centre(centroids_.at<double>(label, 0) + 0.5,
                             centroids_.at<double>(label, 1) + 0.5);
    const double score = area * path_weight(centre, not_floor_.size());
    if (score > best_score) {
      best_score = score;
      best = label;
    }
  }
  return best;
}

double FloorDetectionAgent::blob_distance_m(int label,
                                            std::optional<double> downward_pitch_deg) const {
  if (!downward_pitch_deg.has_value()) return std::numeric_limits<double>::infinity();
  const int cell = descriptors_.cell_size();
  const int image_height = working_.gray().rows;
  // The blob's lowest row: the bottom edge of its lowest cells, the part of
  // it nearest the robot (on a flat floor, lower in the image = nearer).
  const int bottom = std::min(
      image_height,
      (stats_.at<int>(label, cv::CC_STAT_TOP) + stats_.at<int>(label, cv::CC_STAT_HEIGHT)) * cell);
  return floor_distance_m(bottom, image_height, *downward_pitch_deg, settings_.camera_height_m,
                          settings_.vertical_fov_deg);
}

bool FloorDetectionAgent::is_near(double distance_m) const noexcept {
  return settings_.danger_distance_m <= 0.0 || distance_m < settings_.danger_distance_m;
}

float FloorDetectionAgent::evaluate_confidence(const monocle_frame& frame) {
  return static_cast<float>(
      floor_view_confidence(settings_, plugins::common::downward_pitch_deg(frame)));
}

void FloorDetectionAgent::process(const monocle_frame& frame, sdk::Result& result) {
  const std::optional<double> down = plugins::common::downward_pitch_deg(frame);
  const double view_confidence = floor_view_confidence(settings_, down);
  if (!working_.update(frame)) {
    result.set_confidence(0.0F);
    return;
  }
  const cv::Mat& gray = working_.gray();
  descriptors_.compute(gray);
  const cv::Size grid = descriptors_.grid();
  reference_mask_.create(grid, CV_8UC1);
  reference_mask_.setTo(0);
  reference_mask_(reference_cells(grid)).setTo(255);
  model_.update(descriptors_, reference_mask_);

  // Cells unlike every floor exemplar, minus the reference strip (floor by
  // assumption).
  cv::compare(model_.novelty_z(), settings_.novelty_threshold, not_floor_, cv::CMP_GT);
  not_floor_.setTo(0, reference_mask_);

  const int blobs =
      cv::connectedComponentsWithStats(not_floor_, labels_, stats_, centroids_, 8, CV_32S);
  distances_.assign(static_cast<size_t>(std::max(blobs, 1)),
                    std::numeric_limits<double>::infinity());
  for (int label = 1; label < blobs; ++label) {
    distances_[static_cast<size_t>(label)] = blob_distance_m(label, down);
  }
  const int total_cells = grid.area();
  const auto big_enough = [&](int label) {
    return label > 0 &&
           stats_.at<int>(label, cv::CC_STAT_AREA) >= settings_.min_obstacle_share * total_cells;
  };
  // The blob most in the way among the near ones is the obstacle if it is
  // big enough; otherwise the blob most in the way at all, if big enough, is
  // reported (region, distance) but not an obstacle. With the gate off this
  // is exactly the choice without distances. Not facing the floor (no view
  // confidence), the agent has no answer to give: never an obstacle.
  int chosen = blob_in_the_way(blobs, true);
  const bool obstacle = view_confidence > 0.0 && big_enough(chosen);
  if (!obstacle) chosen = blob_in_the_way(blobs, false);
  const bool detected = big_enough(chosen);
  const int reference_count = cv::countNonZero(reference_mask_);
  const int not_floor_count = cv::countNonZero(not_floor_);
  const int blob_cells = detected ? stats_.at<int>(chosen, cv::CC_STAT_AREA) : 0;
  const double distance =
      detected ? distances_[static_cast<size_t>(chosen)] : std::numeric_limits<double>::infinity();
  // How well the rest of the floor matches the model: a floor that looks
  // like its reference everywhere but in one blob is a trustworthy answer;
  // mismatches scattered all over mean the model does not describe it. A
  // far blob is explained as much as a near one.
  const int other_cells = total_cells - reference_count - blob_cells;
  const int other_mismatches = not_floor_count - blob_cells;
  const double consistency =
      other_cells > 0 ? 1.0 - static_cast<double>(other_mismatches) / other_cells : 1.0;

  result.set_obstacle(obstacle);
  result.set_confidence(static_cast<float>(view_confidence * (0.5 + 0.5 * consistency)));
  if (detected) {
    const int cell = descriptors_.cell_size();
    const cv::Rect blob(stats_.at<int>(chosen, cv::CC_STAT_LEFT) * cell,
                        stats_.at<int>(chosen, cv::CC_STAT_TOP) * cell,
                        stats_.at<int>(chosen, cv::CC_STAT_WIDTH) * cell,
                        stats_.at<int>(chosen, cv::CC_STAT_HEIGHT) * cell);
    const cv::Rect box = working_.to_source(blob & cv::Rect(cv::Point(), gray.size()));
    result.set_region(box.x, box.y, box.width, box.height);
  }
  result.add_value("floor_view_confidence", view_confidence);
  result.add_value("floor_consistency", consistency);
  result.add_value("reference_novelty_median", model_.reference_median());
  result.add_value("reference_novelty_spread", model_.reference_spread());
  result.add_value("obstacle_cells", blob_cells);
  // Only with a blob; -1 when its nearest row is at or above the horizon.
  if (detected) result.add_value("distance_m", std::isfinite(distance) ? distance : -1.0);
  result.add_value("not_floor_cells", not_floor_count);
  result.add_value("cells", total_cells);
}

}  // namespace monocle::agents::floor_detection
