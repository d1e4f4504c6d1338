// The appearance of the region ahead as one feature vector: the central
// columns of the frame cut into a coarse grid, and per cell its gray mean,
// its contrast (gray standard deviation), its gradient energy (mean Sobel
// magnitude) and its mean saturation, plus the camera's downward pitch.
//
// Why these: they are what changes as an obstacle comes near (de Croon et
// al. 2021 learn from such low-level cues): a near surface fills more cells,
// its texture grows coarse and its edges leave the grid, a plain wall's
// cells go flat, and the floor's gradient rows move down. All are computed
// on a working image of a few thousand pixels, so the cost is negligible
// beside the teachers'.
#ifndef MONOCLE_APPEARANCE_DISTANCE_APPEARANCE_FEATURES_HPP
#define MONOCLE_APPEARANCE_DISTANCE_APPEARANCE_FEATURES_HPP

#include <monocle/agent_abi.h>
#include <monocle/plugins/common/working_image.hpp>

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace monocle::agents::appearance_distance {

using Features = std::vector<float>;

struct FeatureSettings {
  int working_width;
  double region_width_share;
  int grid_columns;
  int grid_rows;
};

// Numbers per cell, and the frame-wide ones after the cells.
inline constexpr int kPerCell = 4;
inline constexpr int kPerFrame = 1;

class AppearanceFeatures {
 public:
  explicit AppearanceFeatures(const FeatureSettings& settings);

  // The features of `frame` into `into` (its old contents replaced, its
  // buffer reused: no allocation once it has held one frame's). False, and
  // `into` left as it was, without a usable gray plane.
  [[nodiscard]] bool compute(const monocle_frame& frame, Features& into);
  // The same in a vector of its own, or nullopt without a usable gray plane.
  [[nodiscard]] std::optional<Features> compute(const monocle_frame& frame);

  [[nodiscard]] int dimension() const noexcept;
  // What a saved model's features must have been computed with to be
  // comparable with these ("grid=4x6 width=64 region=0.600 per_cell=4 ...").
  [[nodiscard]] std::string signature() const;
  // The described region in the last frame's pixels.
  [[nodiscard]] cv::Rect region_in_frame() const;

 private:
  [[nodiscard]] cv::Rect region_in_working() const;
  void update_saturation(const monocle_frame& frame);

  FeatureSettings settings_;
  plugins::common::WorkingImage working_;
  cv::Mat gradient_x_, gradient_y_, magnitude_;
  cv::Mat colour_, hsv_, saturation_;
};

}  // namespace monocle::agents::appearance_distance

#endif
