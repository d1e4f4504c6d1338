// floor_detection: when the camera faces the floor, find what lies on it.
// Confidence follows the camera's downward pitch (the paper's floor agent);
// detection is appearance-based ground detection against floor exemplars
// (cell_descriptors.hpp, floor_exemplar_model.hpp).
// Method, parameters and formulas: docs/agents-floor-detection.md.
#ifndef MONOCLE_FLOOR_DETECTION_AGENT_HPP
#define MONOCLE_FLOOR_DETECTION_AGENT_HPP

#include "cell_descriptors.hpp"
#include "floor_exemplar_model.hpp"
#include "settings.hpp"

#include <monocle/plugins/common/working_image.hpp>
#include <monocle/sdk/agent_plugin.hpp>

#include <optional>
#include <vector>

namespace monocle::agents::floor_detection {

// Probability that the camera sees the floor the way the agent needs, from
// the downward pitch alone; 0 when the orientation is unknown.
[[nodiscard]] double floor_view_confidence(const Settings& settings,
                                           std::optional<double> downward_pitch_deg);

// How much a blob centred at `centre` (cell coordinates) on a grid of
// `grid` cells is in the robot's way: 1 at the bottom centre, falling off
// sideways (quadratically, 0 at the image edge) and with distance (to one
// half at the top edge).
[[nodiscard]] double path_weight(cv::Point2d centre, cv::Size grid);

// Flat-floor distance (same unit as `camera_height_m`) from the camera's foot
// point to where the ray through image row `row` (continuous, 0 = top edge of
// an image `image_height` rows tall) meets the floor, for a pinhole camera
// pitched down by `downward_pitch_deg` with vertical field of view
// `vertical_fov_deg`. Infinite when the ray points at or above the horizon;
// 0 when it points straight down or behind the camera.
[[nodiscard]] double floor_distance_m(double row, double image_height, double downward_pitch_deg,
                                      double camera_height_m, double vertical_fov_deg);

class FloorDetectionAgent final : public sdk::Agent {
 public:
  FloorDetectionAgent(const sdk::Host& host, const sdk::Params& params);

  float evaluate_confidence(const monocle_frame& frame) override;
  void process(const monocle_frame& frame, sdk::Result& result) override;

 private:
  // The reference strip in cells: whole cells of the bottom-centre strip.
  [[nodiscard]] cv::Rect reference_cells(const cv::Size& grid) const;
  // Label of the not-floor blob most in the robot's way (area x path
  // weight), 0 if none; with `near_only`, only among blobs whose nearest
  // point is within the danger distance. Size is checked by the caller.
  [[nodiscard]] int blob_in_the_way(int blobs, bool near_only) const;
  // Flat-floor distance to the blob's lowest row; infinite without a pitch.
  [[nodiscard]] double blob_distance_m(int label, std::optional<double> downward_pitch_deg) const;
  [[nodiscard]] bool is_near(double distance_m) const noexcept;

  sdk::Host host_;
  Settings settings_;
  plugins::common::WorkingImage working_;
  CellDescriptors descriptors_;
  FloorExemplarModel model_;
  cv::Mat reference_mask_;  // per cell, 255 = inside the reference strip
  cv::Mat not_floor_;       // per cell, 255 = unlike every floor exemplar
  cv::Mat labels_, stats_, centroids_;
  std::vector<double> distances_;  // per blob label, flat-floor distance
};

}  // namespace monocle::agents::floor_detection

#endif
