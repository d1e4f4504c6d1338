#include "floor_detection_agent.hpp"

#include "descriptor.hpp"

#include <monocle/plugins/common/orientation.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace monocle::agents::floor_detection {

namespace {

// Even straight down, the floor model can be wrong (the reference strip may
// hold the obstacle itself), so the pitch alone never promises more.
constexpr double kMostSure = 0.95;

}  // namespace

Settings Settings::from(const sdk::Params& params) {
  return Settings{params.number(keys::kActivePitch),
                  params.integer(keys::kWorkingWidth),
                  params.number(keys::kReferenceWidth),
                  params.number(keys::kReferenceHeight),
                  AppearanceModelSettings{params.integer(keys::kGrayBins),
                                          params.integer(keys::kTextureBins),
                                          params.integer(keys::kCellSize),
                                          params.number(keys::kModelMemory)},
                  params.number(keys::kMatchThreshold),
                  params.number(keys::kMinObstacleShare)};
}

double floor_view_confidence(const Settings& settings, std::optional<double> downward_pitch_deg) {
  if (!downward_pitch_deg.has_value()) return 0.0;
  // Ease-out ramp from the activation pitch to straight down: rises fast
  // once the floor fills the view, saturates towards -90.
  const double ramp =
      plugins::common::linear_ramp(*downward_pitch_deg, settings.active_pitch_deg, 90.0);
  return kMostSure * (1.0 - (1.0 - ramp) * (1.0 - ramp));
}

FloorDetectionAgent::FloorDetectionAgent(const sdk::Host& host, const sdk::Params& params)
    : host_(host),
      settings_(Settings::from(params)),
      working_(settings_.working_width, 0.0),
      model_(settings_.model) {}

cv::Rect FloorDetectionAgent::reference_region(const cv::Size& size) const {
  const int width = std::max(1, static_cast<int>(std::lround(size.width * settings_.reference_width_share)));
  const int height =
      std::max(1, static_cast<int>(std::lround(size.height * settings_.reference_height_share)));
  return {(size.width - width) / 2, size.height - height, width, height};
}

float FloorDetectionAgent::evaluate_confidence(const monocle_frame& frame) {
  return static_cast<float>(
      floor_view_confidence(settings_, plugins::common::downward_pitch_deg(frame)));
}

void FloorDetectionAgent::process(const monocle_frame& frame, sdk::Result& result) {
  const double view_confidence =
      floor_view_confidence(settings_, plugins::common::downward_pitch_deg(frame));
  if (!working_.update(frame)) {
    result.set_confidence(0.0F);
    return;
  }
  const cv::Mat& gray = working_.gray();
  const cv::Rect reference = reference_region(gray.size());
  model_.update(gray, reference);

  // Cells that do not look like the floor, minus the reference strip (floor
  // by assumption), cleaned of isolated cells.
  const cv::Mat& likelihood = model_.cell_likelihood();
  cv::compare(likelihood, settings_.match_threshold, not_floor_, cv::CMP_LT);
  const int cell = model_.cell_size();
  reference_cells_.create(likelihood.size(), CV_8UC1);
  reference_cells_.setTo(0);
  const cv::Rect reference_in_cells(reference.x / cell, reference.y / cell,
                                    (reference.width + cell - 1) / cell,
                                    (reference.height + cell - 1) / cell);
  reference_cells_(reference_in_cells & cv::Rect(cv::Point(), likelihood.size())).setTo(255);
  not_floor_.setTo(0, reference_cells_);
  cv::morphologyEx(not_floor_, not_floor_, cv::MORPH_OPEN,
                   cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2, 2)));

  const int blobs = cv::connectedComponentsWithStats(not_floor_, labels_, stats_, centroids_, 8,
                                                     CV_32S);
  int largest = 0;
  for (int label = 1; label < blobs; ++label) {
    if (largest == 0 || stats_.at<int>(label, cv::CC_STAT_AREA) >
                            stats_.at<int>(largest, cv::CC_STAT_AREA)) {
      largest = label;
    }
  }
  const int total_cells = likelihood.rows * likelihood.cols;
  const int reference_count = cv::countNonZero(reference_cells_);
  const int blob_cells = largest > 0 ? stats_.at<int>(largest, cv::CC_STAT_AREA) : 0;
  const bool obstacle =
      blob_cells > 0 && blob_cells >= settings_.min_obstacle_share * total_cells;
  // How well the rest of the floor matches the model: a floor that looks
  // like its reference everywhere but in one blob is a trustworthy answer;
  // mismatches scattered all over mean the model does not describe it.
  const int other_cells = total_cells - reference_count - (obstacle ? blob_cells : 0);
  const int other_mismatches = cv::countNonZero(not_floor_) - (obstacle ? blob_cells : 0);
  const double consistency =
      other_cells > 0 ? 1.0 - static_cast<double>(other_mismatches) / other_cells : 1.0;

  result.set_obstacle(obstacle);
  result.set_confidence(static_cast<float>(view_confidence * (0.5 + 0.5 * consistency)));
  if (obstacle) {
    // Grown by one cell on every side: the object's border cells mix object
    // and floor, match the floor well enough and are left out of the blob.
    const cv::Rect blob((stats_.at<int>(largest, cv::CC_STAT_LEFT) - 1) * cell,
                        (stats_.at<int>(largest, cv::CC_STAT_TOP) - 1) * cell,
                        (stats_.at<int>(largest, cv::CC_STAT_WIDTH) + 2) * cell,
                        (stats_.at<int>(largest, cv::CC_STAT_HEIGHT) + 2) * cell);
    const cv::Rect box = working_.to_source(blob & cv::Rect(cv::Point(), gray.size()));
    result.set_region(box.x, box.y, box.width, box.height);
  }
  result.add_value("floor_view_confidence", view_confidence);
  result.add_value("floor_consistency", consistency);
  result.add_value("obstacle_cells", blob_cells);
  result.add_value("not_floor_cells", cv::countNonZero(not_floor_));
  result.add_value("cells", total_cells);
}

}  // namespace monocle::agents::floor_detection
