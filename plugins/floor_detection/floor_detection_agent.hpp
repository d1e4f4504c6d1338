// floor_detection: learn the floor just ahead of the robot and say how far
// it stays free. Appearance-based ground detection against floor exemplars
// (cell_descriptors.hpp, floor_exemplar_model.hpp); with the frame's camera,
// a per-column scan for the first non-floor cell gives the free-space
// boundary and the distance ahead (free_space_scan.hpp), at any pitch that
// shows the floor. Without a camera it falls back to the paper's agent:
// active only when looking down, and without distances.
// Method, parameters and formulas: docs/agents-floor-detection.md.
#ifndef MONOCLE_FLOOR_DETECTION_AGENT_HPP
#define MONOCLE_FLOOR_DETECTION_AGENT_HPP

#include "cell_descriptors.hpp"
#include "cell_geometry.hpp"
#include "contact_track.hpp"
#include "floor_confidence.hpp"
#include "floor_exemplar_model.hpp"
#include "free_space_scan.hpp"
#include "settings.hpp"

#include <monocle/plugins/common/working_image.hpp>
#include <monocle/sdk/agent_plugin.hpp>

#include <optional>
#include <vector>

namespace monocle::agents::floor_detection {

// How much a blob centred at `centre` (cell coordinates) on a grid of
// `grid` cells is in the robot's way, without geometry: 1 at the bottom
// centre, falling off sideways (quadratically, 0 at the image edge) and with
// distance (to one half at the top edge).
[[nodiscard]] double path_weight(cv::Point2d centre, cv::Size grid);

class FloorDetectionAgent final : public sdk::Agent {
 public:
  FloorDetectionAgent(const sdk::Host& host, const sdk::Params& params);

  float evaluate_confidence(const monocle_frame& frame) override;
  void process(const monocle_frame& frame, sdk::Result& result) override;

 private:
  // The reference strip in cells: whole cells of the bottom-centre strip.
  [[nodiscard]] cv::Rect reference_cells(const cv::Size& grid) const;
  // Describes the working image and judges every cell against the floor
  // model; afterwards not_floor_ holds the cells unlike the floor.
  void classify_cells(const monocle_frame& frame);
  // Most cells outside the reference strip look like the floor model.
  [[nodiscard]] bool view_explained_by_memory() const;
  // The frame's colour image reduced to the working size, as HSV; empty for
  // a gray source or without hue bins.
  void update_hsv(const monocle_frame& frame);
  // With the frame's camera: free space, distance ahead, danger rule.
  void report_with_camera(const monocle_frame& frame, const plugins::common::FloorCamera& camera,
                          sdk::Result& result);
  // Without one: the blob most in the way, when looking down.
  void report_by_pitch(const monocle_frame& frame, sdk::Result& result);
  // Label of the not-floor blob most in the robot's way (area x path
  // weight), 0 if none.
  [[nodiscard]] int blob_in_the_way(int blobs) const;
  [[nodiscard]] cv::Rect blob_box_in_frame(int label) const;
  // Cells not floor but part of blobs too small to count (stray mismatches).
  [[nodiscard]] int drop_small_blobs(int blobs, int min_cells);

  sdk::Host host_;
  Settings settings_;
  plugins::common::WorkingImage working_;
  CellDescriptors descriptors_;
  FloorExemplarModel model_;
  CellGeometry geometry_;
  ContactTrack track_;
  // Floor quality of the last processed frame, for the cheap confidence.
  double last_quality_ = 0.5;
  cv::Mat colour_, hsv_;
  cv::Mat reference_mask_;  // per cell, 255 = inside the reference strip
  cv::Mat not_floor_;       // per cell, 255 = unlike every floor exemplar
  cv::Mat unsure_;          // per cell, 255 = not clearly floor (z above half the threshold)
  cv::Mat near_not_floor_;  // unsure_ grown by one cell: not learnt as floor
  cv::Mat below_horizon_;   // per cell, 255 = its bottom edge sees the floor
  cv::Mat labels_, stats_, centroids_;
  FreeSpace free_space_;              // scan_free_space's output, reused
  std::vector<cv::Vec3f> row_means_;  // refine_contact_row's scratch
};

}  // namespace monocle::agents::floor_detection

#endif
