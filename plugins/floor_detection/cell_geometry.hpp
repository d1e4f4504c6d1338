// Where each cell of the working grid lies on the floor: the flat-floor
// distance of its bottom edge (the part of whatever stands in the cell that
// is nearest the robot) and the lateral span of that edge on the floor, from
// the frame's camera (plugins/common/floor_geometry.hpp). Recomputed only
// when the camera, the orientation or the grid change.
#ifndef MONOCLE_FLOOR_DETECTION_CELL_GEOMETRY_HPP
#define MONOCLE_FLOOR_DETECTION_CELL_GEOMETRY_HPP

#include <monocle/plugins/common/floor_geometry.hpp>

#include <opencv2/core.hpp>

#include <vector>

namespace monocle::agents::floor_detection {

struct CellFloor {
  bool below_horizon = false;  // the bottom edge sees the floor ahead
  double distance_m = 0.0;     // forward distance of the bottom edge's centre; inf if not
  double left_m = 0.0;         // lateral floor position of the bottom edge's ends
  double right_m = 0.0;
};

class CellGeometry {
 public:
  // `grid` cells of `cell_px` working pixels; `source_per_working` maps
  // working pixels to the frame's pixels, where the camera's intrinsics hold.
  void update(const plugins::common::FloorCamera& camera, cv::Size grid, int cell_px,
              cv::Point2d source_per_working);

  [[nodiscard]] const CellFloor& at(int row, int column) const {
    return cells_[static_cast<size_t>(row) * static_cast<size_t>(grid_.width) +
                  static_cast<size_t>(column)];
  }
  [[nodiscard]] cv::Size grid() const noexcept { return grid_; }
  // Share of the cells whose bottom edge sees the floor.
  [[nodiscard]] double below_horizon_share() const noexcept { return below_share_; }

 private:
  [[nodiscard]] bool same_as_last(const plugins::common::FloorCamera& camera, cv::Size grid,
                                  int cell_px, cv::Point2d scale) const;

  plugins::common::FloorCamera camera_{};
  cv::Size grid_;
  int cell_px_ = 0;
  cv::Point2d scale_;
  bool valid_ = false;
  std::vector<CellFloor> cells_;
  double below_share_ = 0.0;
};

}  // namespace monocle::agents::floor_detection

#endif
