// Time to contact per object: the flow field split into independently
// expanding regions by sequential robust similarity fits.
//
// One similarity for the whole frame follows whatever has most points, often
// a far, slowly expanding (or static) background, so a closing object that
// covers a fraction of a wide frame is averaged away. Here the dominant
// motion is fitted first (RANSAC), its inliers are taken out, and the fit is
// repeated on what remains, up to max_regions times. Each fit's inliers are
// cut to their largest spatially connected patch (a coarse cell grid), which
// is the region: an object is one connected patch of the image, a motion
// shared by scattered points is a coincidence. Its scale is refitted by least
// squares on the patch alone.
//
// An approached surface expands about its focus of expansion (FOE); a region
// is on the path when its own FOE lies inside it (the camera, or the object,
// is heading into it). A near patch of floor or wall beside the path expands
// fast too, but about a FOE outside itself, so it is not chosen, and a ring of
// equally near structure around the heading is not either, because the FOE
// must fall on the patch, not merely inside its bounding box.
#ifndef MONOCLE_PLUGINS_OPTICAL_FLOW_EXPANDING_REGIONS_HPP
#define MONOCLE_PLUGINS_OPTICAL_FLOW_EXPANDING_REGIONS_HPP

#include "expansion_fit.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace monocle::agents::optical_flow {

struct RegionSettings {
  int max_regions;        // sequential fits per frame
  int min_region_points;  // fewer connected inliers: no region
  double ransac_threshold_px;
  double max_ttc_s;
};

// x' = [a -b; b a] x + t: scale hypot(a, b), rotation atan2(b, a).
struct Similarity {
  double a = 1.0;
  double b = 0.0;
  cv::Point2d t{0.0, 0.0};
};

struct ExpandingRegion {
  double scale = 1.0;  // > 1 expanding (approaching)
  double rotation_rad = 0.0;
  double ttc_s = 0.0;  // dt / (scale - 1); infinite when not approaching
  std::optional<cv::Point2d> focus_of_expansion;
  cv::Rect box;  // bounding box of the members in the newer frame, frame pixels
  int members = 0;
  bool on_path = false;      // its own FOE lies on it
  bool foe_in_view = false;  // its own FOE lies within the image
};

class ExpandingRegionFinder {
 public:
  explicit ExpandingRegionFinder(const RegionSettings& settings) : settings_(settings) {}

  // Regions in the order found (dominant motion first), from the pairs
  // `from` -> `to` tracked over `dt_s` in an image of `image_size`; `spacing_px`
  // is the typical distance between tracked points, which sets the grid that
  // decides what is connected.
  const std::vector<ExpandingRegion>& find(const std::vector<cv::Point2f>& from,
                                           const std::vector<cv::Point2f>& to, double dt_s,
                                           const cv::Size& image_size, double spacing_px);

  // Points that agree with the motion of some region in the last find()
  // (its fit's inliers, connected to it or not).
  [[nodiscard]] int explained() const noexcept { return explained_; }

 private:
  struct Grid {
    double cell_px = 1.0;
    int columns = 1;
    int rows = 1;
    [[nodiscard]] int cell_of(const cv::Point2f& point) const;
  };

  // Keeps the inliers of the largest 8-connected patch of grid cells;
  // returns the indices (into the full pair list) of the members.
  void connected_members(const Grid& grid, const std::vector<int>& inliers);
  [[nodiscard]] ExpandingRegion describe(const Grid& grid, double dt_s, const cv::Size& image_size);
  // The least-squares similarity of the members, trimming those well off it
  // (members_ keeps the survivors).
  [[nodiscard]] Similarity trimmed_fit();
  // The members' median ratio of pairwise distances, now over then.
  [[nodiscard]] double median_distance_ratio(double min_distance_px);

  RegionSettings settings_;
  std::vector<ExpandingRegion> regions_;
  int explained_ = 0;
  // Scratch reused from frame to frame.
  std::vector<int> remaining_;
  std::vector<int> inliers_;
  std::vector<int> members_;
  std::vector<int> per_label_;  // connected_members()'s inliers per patch, reused
  std::vector<int> trimmed_;
  std::vector<double> residuals_;
  std::vector<double> sorted_residuals_;
  std::vector<double> ratios_;
  std::vector<cv::Point2f> fit_from_;
  std::vector<cv::Point2f> fit_to_;
  std::vector<std::uint8_t> mask_;
  std::vector<std::uint8_t> taken_;
  cv::Mat occupied_;
  cv::Mat labels_;
  cv::Mat stats_;
  cv::Mat centroids_;
  const std::vector<cv::Point2f>* from_ = nullptr;
  const std::vector<cv::Point2f>* to_ = nullptr;
};

// The region on the path with the smallest time to contact (an approaching
// one before one that is not). When none is, the dominant motion if its FOE
// is in view: approaching a 3D scene, the field as a whole expands about the
// heading, where often nothing is tracked (a plain patch, sky) so no patch
// covers it; the heading in view still means the camera closes on what it
// sees. nullptr when neither.
[[nodiscard]] const ExpandingRegion* nearest_on_path(const std::vector<ExpandingRegion>& regions);

}  // namespace monocle::agents::optical_flow

#endif
