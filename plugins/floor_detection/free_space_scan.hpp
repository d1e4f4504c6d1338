// The free-space boundary of a cell grid (Ulrich and Nourbakhsh 2000's
// "polar" scan, in image columns): in every cell column, upward from the
// bottom edge of the image, the first cell that is not floor; its bottom
// edge's floor distance is how far that column is free. Blocked cells whose
// bottom edge is at or above the horizon, or beyond the range, leave the
// column free as far as the agent can tell (infinity). The nearest blocked
// cell whose floor span overlaps the robot's path is the distance ahead.
#ifndef MONOCLE_FLOOR_DETECTION_FREE_SPACE_SCAN_HPP
#define MONOCLE_FLOOR_DETECTION_FREE_SPACE_SCAN_HPP

#include "cell_geometry.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace monocle::agents::floor_detection {

struct FreeSpaceSettings {
  double path_width_m;  // the robot's width: the floor it sweeps ahead
  double max_range_m;   // farther blocked cells do not count (the floor too compressed)
  int bins;             // column bins of the reported boundary
};

struct FreeSpace {
  std::vector<float> bins_m;      // per column bin, left to right; inf = free
  std::vector<double> columns_m;  // per cell column, left to right; inf = free
  double ahead_m = 0.0;           // nearest blocked distance on the path; inf = free
  cv::Point ahead_cell{-1, -1};   // its cell (x = column, y = row); -1 when free
  int floor_cells = 0;            // cells below the horizon seen free before the first block
};

// `blocked`: CV_8UC1 over the cell grid, non-zero = not floor. `frame_width`
// in frame pixels, `cell_width` the frame pixels one cell column spans.
[[nodiscard]] FreeSpace scan_free_space(const cv::Mat& blocked, const CellGeometry& geometry,
                                        const FreeSpaceSettings& settings, double frame_width,
                                        double cell_width);
// The same into `result`, whose vectors are reused (an agent keeps one from
// frame to frame: no allocation once warm).
void scan_free_space(const cv::Mat& blocked, const CellGeometry& geometry,
                     const FreeSpaceSettings& settings, double frame_width, double cell_width,
                     FreeSpace& result);

}  // namespace monocle::agents::floor_detection

#endif
