#include "floor_detection_agent.hpp"

#include "contact_row.hpp"
#include "free_space_scan.hpp"

#include <monocle/plugins/common/danger_rule.hpp>
#include <monocle/plugins/common/orientation.hpp>
#include <monocle/sdk/opencv.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace monocle::agents::floor_detection {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Below this closing speed the distance ahead is not shrinking: TTC infinite.
constexpr double kLeastClosingSpeed = 0.05;  // m/s
// A new distance this far (share) off the track's line is another obstacle.
constexpr double kTrackJump = 0.35;

cv::Size frame_size(const monocle_frame& frame) {
  return {frame.gray.width, frame.gray.height};
}

// How far the floor contact seen at `pixel` (frame pixels) is: its depth
// along the optical axis, the measure of the danger rule's distance and of a
// time to contact (the same as the forward distance for a level camera).
double contact_depth_m(const plugins::common::FloorCamera& camera, cv::Point2d pixel) {
  const auto point = plugins::common::floor_point_m(camera, pixel);
  if (!point.has_value()) return kInfinity;
  return plugins::common::floor_point_depth_m(camera, *point);
}

}  // namespace

double path_weight(cv::Point2d centre, cv::Size grid) {
  const double half_width = grid.width / 2.0;
  const double lateral = std::min(1.0, std::fabs(centre.x - half_width) / half_width);
  const double nearness = std::clamp(centre.y / grid.height, 0.0, 1.0);
  return (1.0 - lateral * lateral) * (0.5 + 0.5 * nearness);
}

FloorDetectionAgent::FloorDetectionAgent(const sdk::Host& host, const sdk::Params& params)
    : host_(host),
      settings_(read_settings(params)),
      working_(settings_.working_width, 0.0),
      descriptors_(settings_.descriptors),
      model_(settings_.exemplars),
      track_(settings_.track_window_s, kTrackJump) {}

cv::Rect FloorDetectionAgent::reference_cells(const cv::Size& grid) const {
  const int width = std::clamp(
      static_cast<int>(std::lround(grid.width * settings_.reference_width_share)), 1, grid.width);
  const int height =
      std::clamp(static_cast<int>(std::lround(grid.height * settings_.reference_height_share)), 1,
                 grid.height);
  return {(grid.width - width) / 2, grid.height - height, width, height};
}

int FloorDetectionAgent::blob_in_the_way(int blobs) const {
  int best = 0;
  double best_score = 0.0;
  for (int label = 1; label < blobs; ++label) {
    const int area = stats_.at<int>(label, cv::CC_STAT_AREA);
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

cv::Rect FloorDetectionAgent::blob_box_in_frame(int label) const {
  const int cell = descriptors_.cell_size();
  const cv::Rect blob(stats_.at<int>(label, cv::CC_STAT_LEFT) * cell,
                      stats_.at<int>(label, cv::CC_STAT_TOP) * cell,
                      stats_.at<int>(label, cv::CC_STAT_WIDTH) * cell,
                      stats_.at<int>(label, cv::CC_STAT_HEIGHT) * cell);
  return working_.to_source(blob & cv::Rect(cv::Point(), working_.gray().size()));
}

int FloorDetectionAgent::drop_small_blobs(int blobs, int min_cells) {
  int dropped = 0;
  bool any_small = false;
  for (int label = 1; label < blobs; ++label) {
    const int area = stats_.at<int>(label, cv::CC_STAT_AREA);
    if (area >= min_cells) continue;
    stats_.at<int>(label, cv::CC_STAT_AREA) = 0;
    dropped += area;
    any_small = true;
  }
  if (!any_small) return 0;
  // One pass over the grid clears every dropped blob's cells (their area is
  // now 0), instead of a mask per blob: no allocation per frame.
  for (int y = 0; y < labels_.rows; ++y) {
    const auto* const label_row = labels_.ptr<int>(y);
    auto* const cell_row = not_floor_.ptr<uint8_t>(y);
    for (int x = 0; x < labels_.cols; ++x) {
      const int label = label_row[x];
      if (label > 0 && stats_.at<int>(label, cv::CC_STAT_AREA) == 0) cell_row[x] = 0;
    }
  }
  return dropped;
}

void FloorDetectionAgent::update_hsv(const monocle_frame& frame) {
  const monocle_image_view& image = frame.image;
  if (settings_.descriptors.hue_bins <= 0 || image.data == nullptr ||
      image.format != MONOCLE_PIXEL_BGR8) {
    colour_.release();
    hsv_.release();
    return;
  }
  const cv::Mat source = sdk::view_of(image);  // borrowed for this call, read only
  cv::resize(source, colour_, working_.gray().size(), 0.0, 0.0, cv::INTER_AREA);
  cv::cvtColor(colour_, hsv_, cv::COLOR_BGR2HSV);
}

void FloorDetectionAgent::classify_cells(const monocle_frame& frame) {
  update_hsv(frame);
  descriptors_.compute(working_.gray(), hsv_);
  const cv::Size grid = descriptors_.grid();
  reference_mask_.create(grid, CV_8UC1);
  reference_mask_.setTo(0);
  reference_mask_(reference_cells(grid)).setTo(255);
  model_.update(descriptors_, reference_mask_);
  cv::compare(model_.novelty_z(), settings_.novelty_threshold, not_floor_, cv::CMP_GT);
  // Until the model has a memory to check it against, the reference strip
  // is floor by assumption; afterwards a strip cell unlike the remembered
  // floor is an obstacle just ahead (floor_exemplar_model.hpp).
  if (!model_.reference_checked()) not_floor_.setTo(0, reference_mask_);
  // Not learnt as floor: cells that are not clearly floor (above half the
  // threshold: the blurred, pooled edge of an approaching obstacle is a
  // mixture that stays under the threshold) and their neighbours, whose
  // pooled descriptors share their pixels. Learnt, each would bring the
  // obstacle's look a little into the floor model, frame after frame.
  cv::compare(model_.novelty_z(), 0.5 * settings_.novelty_threshold, unsure_, cv::CMP_GT);
  if (!model_.reference_checked()) unsure_.setTo(0, reference_mask_);
  cv::dilate(unsure_, near_not_floor_, cv::Mat());
  model_.remember(near_not_floor_, view_explained_by_memory());
}

bool FloorDetectionAgent::view_explained_by_memory() const {
  // Half the cells outside the strip floor-like: the model still describes
  // the floor the robot is on.
  const int outside = not_floor_.size().area() - cv::countNonZero(reference_mask_);
  if (outside <= 0) return false;
  const int unlike_outside =
      cv::countNonZero(not_floor_) - cv::countNonZero(not_floor_ & reference_mask_);
  return 2 * unlike_outside < outside;
}

float FloorDetectionAgent::evaluate_confidence(const monocle_frame& frame) {
  if (const auto camera = plugins::common::floor_camera_of(frame); camera.has_value()) {
    return static_cast<float>(kMostSure *
                              geometric_view(below_horizon_share(*camera, frame_size(frame))) *
                              last_quality_);
  }
  return static_cast<float>(floor_view_confidence(settings_.active_pitch_deg,
                                                  plugins::common::downward_pitch_deg(frame)));
}

void FloorDetectionAgent::process(const monocle_frame& frame, sdk::Result& result) {
  const std::optional<plugins::common::FloorCamera> camera =
      plugins::common::floor_camera_of(frame);
  const std::optional<double> pitch = plugins::common::downward_pitch_deg(frame);
  // Neither a camera nor a pitch: nothing tells where the floor is, so the
  // answer is "no obstacle, confidence 0" whatever the cells look like.
  // Classifying them anyway cost about 2.5 ms a frame at 640x480 and would
  // teach the floor memory from a strip that need not be floor.
  if (!camera.has_value() && !pitch.has_value()) {
    result.set_confidence(0.0F);
    result.add_value("floor_view_confidence", 0.0);
    return;
  }
  if (!working_.update(frame)) {
    result.set_confidence(0.0F);
    return;
  }
  classify_cells(frame);
  if (camera.has_value()) {
    report_with_camera(frame, *camera, result);
  } else {
    report_by_pitch(frame, result);
  }
  result.add_value("reference_novelty_median", model_.reference_median());
  result.add_value("reference_novelty_spread", model_.reference_spread());
  result.add_value("reference_outliers", model_.reference_outliers());
  result.add_value("not_floor_cells", cv::countNonZero(not_floor_));
  result.add_value("cells", not_floor_.size().area());
}

void FloorDetectionAgent::report_with_camera(const monocle_frame& frame,
                                             const plugins::common::FloorCamera& camera,
                                             sdk::Result& result) {
  const cv::Size grid = descriptors_.grid();
  const int cell = descriptors_.cell_size();
  const cv::Size working = working_.gray().size();
  const cv::Point2d scale(static_cast<double>(frame.gray.width) / working.width,
                          static_cast<double>(frame.gray.height) / working.height);
  geometry_.update(camera, grid, cell, scale);
  below_horizon_.create(grid, CV_8UC1);
  for (int row = 0; row < grid.height; ++row) {
    for (int column = 0; column < grid.width; ++column) {
      below_horizon_.at<uint8_t>(row, column) = geometry_.at(row, column).below_horizon ? 255 : 0;
    }
  }
  // Above the horizon nothing stands on the floor at a distance: those
  // cells only tell how distinct the floor model is.
  const int above_cells = grid.area() - cv::countNonZero(below_horizon_);
  const int above_unlike =
      cv::countNonZero(not_floor_) - cv::countNonZero(not_floor_ & below_horizon_);
  not_floor_ &= below_horizon_;

  const int blobs =
      cv::connectedComponentsWithStats(not_floor_, labels_, stats_, centroids_, 8, CV_32S);
  const int min_cells =
      std::max(1, static_cast<int>(std::ceil(settings_.min_obstacle_share * grid.area())));
  const int stray_cells = drop_small_blobs(blobs, min_cells);
  scan_free_space(not_floor_, geometry_, settings_.free_space, frame.gray.width, cell * scale.x,
                  free_space_);
  const FreeSpace& free = free_space_;

  // The distance ahead, and its track over time. When the nearest blocked
  // cell is in the bottom row the contact point is below the image: the
  // obstacle is at most that near, and nearer by the track's closing speed.
  double distance = kInfinity;
  const bool contact_below_image = free.ahead_cell.y == grid.height - 1;
  if (free.ahead_cell.x >= 0) {
    int row = (free.ahead_cell.y + 1) * cell;
    if (!contact_below_image) {
      // The cell grid knows the contact to a cell; the colour step near the
      // blocked cell's bottom edge knows it to a row.
      const ContactSearch search{.left = free.ahead_cell.x * cell,
                                 .right = (free.ahead_cell.x + 1) * cell,
                                 .coarse_row = row,
                                 .above = 2 * cell,
                                 .below = cell / 2,
                                 .half_window = std::max(1, cell / 4)};
      const cv::Mat& image = colour_.empty() ? working_.gray() : colour_;
      row = refine_contact_row(image, search, row_means_);
    }
    distance = contact_depth_m(camera, {(free.ahead_cell.x + 0.5) * cell * scale.x, row * scale.y});
  }
  if (!std::isfinite(distance)) {
    track_.clear();
  } else if (contact_below_image) {
    if (const auto carried = track_.carried_to(frame.timestamp_s); carried.has_value()) {
      distance = std::min(distance, *carried);
    }
  } else {
    track_.add(frame.timestamp_s, distance);
  }
  std::optional<double> ttc;
  const std::optional<double> closing = track_.closing_speed();
  if (std::isfinite(distance) && closing.has_value()) {
    ttc = *closing > kLeastClosingSpeed ? distance / *closing : kInfinity;
  }
  const plugins::common::DangerRule rule = plugins::common::danger_rule_of(frame);
  result.set_obstacle(plugins::common::is_dangerous(rule, distance, ttc));
  result.set_distance(distance);
  if (ttc.has_value()) result.set_ttc(*ttc);
  if (free.ahead_cell.x >= 0) {
    const cv::Rect box = blob_box_in_frame(labels_.at<int>(free.ahead_cell.y, free.ahead_cell.x));
    result.set_region(box.x, box.y, box.width, box.height);
  }
  result.set_free_space(free.bins_m.data(), free.bins_m.size());

  const FloorEvidence evidence{
      .floor_seen_share = static_cast<double>(free.floor_cells) / grid.area(),
      .consistency =
          1.0 - static_cast<double>(stray_cells) / std::max(1, free.floor_cells + stray_cells),
      .distinctness = above_cells > 0 ? static_cast<double>(above_unlike) / above_cells : 1.0,
      .memory_checked = model_.reference_checked(),
      .strip_unlike_share = static_cast<double>(model_.reference_outliers()) /
                            std::max(1, cv::countNonZero(reference_mask_)),
      .contact_below_image = contact_below_image,
  };
  last_quality_ = floor_quality(evidence);
  const double view = geometric_view(below_horizon_share(camera, frame_size(frame)));
  result.set_confidence(static_cast<float>(kMostSure * view * last_quality_));
  result.add_value("floor_view", view);
  result.add_value("floor_quality", last_quality_);
  result.add_value("floor_seen_share", evidence.floor_seen_share);
  result.add_value("floor_consistency", evidence.consistency);
  result.add_value("floor_distinctness", evidence.distinctness);
  result.add_value("floor_grounds", floor_grounds(evidence));
  result.add_value("closing_speed_mps", closing.value_or(0.0));
  result.add_value("contact_below_image", contact_below_image ? 1.0 : 0.0);
}

void FloorDetectionAgent::report_by_pitch(const monocle_frame& frame, sdk::Result& result) {
  const double view_confidence =
      floor_view_confidence(settings_.active_pitch_deg, plugins::common::downward_pitch_deg(frame));
  const int total_cells = not_floor_.size().area();
  const int blobs =
      cv::connectedComponentsWithStats(not_floor_, labels_, stats_, centroids_, 8, CV_32S);
  const int min_cells =
      std::max(1, static_cast<int>(std::ceil(settings_.min_obstacle_share * total_cells)));
  const int stray_cells = drop_small_blobs(blobs, min_cells);
  const int chosen = blob_in_the_way(blobs);
  // Not facing the floor (no view confidence), the agent has no answer to
  // give: never an obstacle.
  const bool obstacle = view_confidence > 0.0 && chosen > 0;
  const int blob_cells = chosen > 0 ? stats_.at<int>(chosen, cv::CC_STAT_AREA) : 0;
  // How well the rest of the floor matches the model: a floor that looks
  // like its reference everywhere but in one blob is a trustworthy answer;
  // mismatches scattered all over mean the model does not describe it.
  const int reference_count = cv::countNonZero(reference_mask_);
  const int other_cells = total_cells - reference_count - blob_cells;
  const int other_mismatches = cv::countNonZero(not_floor_) - blob_cells + stray_cells;
  const double consistency =
      other_cells > 0 ? 1.0 - static_cast<double>(other_mismatches) / other_cells : 1.0;
  result.set_obstacle(obstacle);
  result.set_confidence(static_cast<float>(view_confidence * (0.5 + 0.5 * consistency)));
  if (chosen > 0) {
    const cv::Rect box = blob_box_in_frame(chosen);
    result.set_region(box.x, box.y, box.width, box.height);
  }
  result.add_value("floor_view_confidence", view_confidence);
  result.add_value("floor_consistency", consistency);
  result.add_value("obstacle_cells", blob_cells);
}

}  // namespace monocle::agents::floor_detection
