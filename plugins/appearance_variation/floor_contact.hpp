// Where the plain surface stands on the floor, in metres.
//
// A wall or a box rests on the floor: the bottom edge of its plain region,
// when the floor below it is visible (and not part of the region), is a floor
// point, and the frame's camera turns its image row into a distance
// (plugins/common/floor_geometry.hpp; Ulrich and Nourbakhsh 2000). The edge is
// found per central cell column, refined on the full-resolution gray plane
// to the first rows below the region's lowest cell that no longer look like
// the surface (mean gray or texture).
// When the region reaches the bottom of the image in most central columns
// the contact is out of view, and all that is known is that the surface is
// nearer than the floor seen at the bottom row.
#ifndef MONOCLE_APPEARANCE_VARIATION_FLOOR_CONTACT_HPP
#define MONOCLE_APPEARANCE_VARIATION_FLOOR_CONTACT_HPP

#include "low_variation_region.hpp"

#include <monocle/plugins/common/floor_geometry.hpp>

#include <opencv2/core.hpp>

#include <optional>
#include <utility>
#include <vector>

namespace monocle::agents::appearance_variation {

struct FloorContact {
  // Distance of the contact in the central columns (their lower quartile:
  // the nearer part of the surface ahead; a column whose contact is below
  // the image counts as the bottom bound); +inf when the bottom edge is at
  // or above the horizon (sky, ceiling, a surface far away). Set when the
  // contact is seen in at least half the columns.
  std::optional<double> distance_m;
  // The floor distance at the bottom image row: an upper bound of the
  // surface's distance when its contact is out of view.
  double bottom_bound_m = 0.0;
  // The same over the columns whose foot is in view only: what moves with
  // the approach, for the closing speed (the bound does not move).
  std::optional<double> seen_distance_m;
  // The quartile is a column below the view: the distance is a bound (the
  // surface is at most that far), not a measurement.
  bool bounded = false;
  int visible_columns = 0;       // central columns whose contact is seen
  int central_columns = 0;       // central columns the surface occupies
  double contact_row_px = -1.0;  // source row of the reported contact (diagnostic)
};

// The buffers find_floor_contact() works in, kept by the agent from frame to
// frame so that a warm agent allocates nothing.
struct FloorContactScratch {
  std::vector<double> means;                         // per source row of the searched window
  std::vector<double> textures;                      // the same rows' mean |horizontal difference|
  std::vector<double> work;                          // median_and_spread's copy
  std::vector<std::pair<double, double>> distances;  // (metres, source row) per column
  std::vector<double> seen;                          // metres, feet in view only
};

// `source` is the frame's gray plane; the finder's last find() ran on the
// working image made from it (the cells cover the same share of both).
[[nodiscard]] FloorContact find_floor_contact(const LowVariationRegionFinder& finder,
                                              const cv::Mat& source,
                                              const plugins::common::FloorCamera& camera,
                                              FloorContactScratch& scratch);

}  // namespace monocle::agents::appearance_variation

#endif
