#include "free_space_scan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace monocle::agents::floor_detection {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct ColumnScan {
  double free_m = kInfinity;
  int blocked_row = -1;
  int floor_cells = 0;
};

ColumnScan scan_column(const cv::Mat& blocked, const CellGeometry& geometry, int column,
                       double max_range_m) {
  ColumnScan scan;
  for (int row = blocked.rows - 1; row >= 0; --row) {
    const CellFloor& cell = geometry.at(row, column);
    if (!cell.below_horizon || cell.distance_m > max_range_m) break;
    if (blocked.at<uint8_t>(row, column) != 0) {
      scan.free_m = cell.distance_m;
      scan.blocked_row = row;
      break;
    }
    ++scan.floor_cells;
  }
  return scan;
}

}  // namespace

FreeSpace scan_free_space(const cv::Mat& blocked, const CellGeometry& geometry,
                          const FreeSpaceSettings& settings, double frame_width,
                          double cell_width) {
  FreeSpace result;
  scan_free_space(blocked, geometry, settings, frame_width, cell_width, result);
  return result;
}

void scan_free_space(const cv::Mat& blocked, const CellGeometry& geometry,
                     const FreeSpaceSettings& settings, double frame_width, double cell_width,
                     FreeSpace& result) {
  result.ahead_m = kInfinity;
  result.ahead_cell = {-1, -1};
  result.floor_cells = 0;
  const double half_path = 0.5 * settings.path_width_m;
  std::vector<double>& column_free = result.columns_m;
  column_free.assign(static_cast<size_t>(blocked.cols), kInfinity);
  for (int column = 0; column < blocked.cols; ++column) {
    const ColumnScan scan = scan_column(blocked, geometry, column, settings.max_range_m);
    column_free[static_cast<size_t>(column)] = scan.free_m;
    result.floor_cells += scan.floor_cells;
    if (scan.blocked_row < 0) continue;
    const CellFloor& cell = geometry.at(scan.blocked_row, column);
    const bool on_path = cell.right_m >= -half_path && cell.left_m <= half_path;
    if (on_path && cell.distance_m < result.ahead_m) {
      result.ahead_m = cell.distance_m;
      result.ahead_cell = {column, scan.blocked_row};
    }
  }

  // Each bin is as free as the least free cell column overlapping it; a bin
  // past the last whole cell (the grid's remainder) takes the last column.
  const int bins = std::max(1, settings.bins);
  result.bins_m.assign(static_cast<size_t>(bins), std::numeric_limits<float>::infinity());
  for (int bin = 0; bin < bins; ++bin) {
    const double left = frame_width * bin / bins;
    const double right = frame_width * (bin + 1) / bins;
    const int first =
        std::clamp(static_cast<int>(std::floor(left / cell_width)), 0, blocked.cols - 1);
    const int last =
        std::clamp(static_cast<int>(std::ceil(right / cell_width)) - 1, first, blocked.cols - 1);
    double free_m = kInfinity;
    for (int column = first; column <= last; ++column) {
      free_m = std::min(free_m, column_free[static_cast<size_t>(column)]);
    }
    result.bins_m[static_cast<size_t>(bin)] = static_cast<float>(free_m);
  }
}

}  // namespace monocle::agents::floor_detection
