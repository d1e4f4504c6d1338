#include "cell_geometry.hpp"

#include <limits>

namespace monocle::agents::floor_detection {

using plugins::common::floor_point_m;
using plugins::common::FloorCamera;

bool CellGeometry::same_as_last(const FloorCamera& camera, cv::Size grid, int cell_px,
                                cv::Point2d scale) const {
  return valid_ && grid == grid_ && cell_px == cell_px_ && scale == scale_ &&
         camera.height_m == camera_.height_m && camera.fx == camera_.fx &&
         camera.fy == camera_.fy && camera.cx == camera_.cx && camera.cy == camera_.cy &&
         camera.k1 == camera_.k1 && camera.k2 == camera_.k2 &&
         camera.pitch_rad == camera_.pitch_rad && camera.roll_rad == camera_.roll_rad;
}

void CellGeometry::update(const FloorCamera& camera, cv::Size grid, int cell_px,
                          cv::Point2d source_per_working) {
  if (same_as_last(camera, grid, cell_px, source_per_working)) return;
  camera_ = camera;
  grid_ = grid;
  cell_px_ = cell_px;
  scale_ = source_per_working;
  valid_ = true;
  cells_.assign(static_cast<size_t>(grid.area()), CellFloor{});
  int below = 0;
  for (int row = 0; row < grid.height; ++row) {
    const double bottom = (row + 1) * cell_px * source_per_working.y;
    for (int column = 0; column < grid.width; ++column) {
      const double left = column * cell_px * source_per_working.x;
      const double right = (column + 1) * cell_px * source_per_working.x;
      CellFloor& cell = cells_[static_cast<size_t>(row) * static_cast<size_t>(grid.width) +
                               static_cast<size_t>(column)];
      const auto centre = floor_point_m(camera, {0.5 * (left + right), bottom});
      const auto left_point = floor_point_m(camera, {left, bottom});
      const auto right_point = floor_point_m(camera, {right, bottom});
      if (!centre || !left_point || !right_point || centre->y <= 0.0) {
        cell.distance_m = std::numeric_limits<double>::infinity();
        continue;
      }
      cell.below_horizon = true;
      cell.distance_m = centre->y;
      cell.left_m = std::min(left_point->x, right_point->x);
      cell.right_m = std::max(left_point->x, right_point->x);
      ++below;
    }
  }
  below_share_ = grid.area() > 0 ? static_cast<double>(below) / grid.area() : 0.0;
}

}  // namespace monocle::agents::floor_detection
