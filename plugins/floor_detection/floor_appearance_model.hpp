// Appearance-based ground detection (Ulrich and Nourbakhsh, 2000), for gray
// images: every pixel is described by its local mean gray level and its local
// gradient energy (texture), the floor's joint histogram of the two is learnt
// from a reference region assumed to be floor, and back-projecting it tells,
// per cell, how floor-like the image is there. Texture matters because a
// printed or patterned floor spans most gray levels: a dark smooth object is
// told from dark ink lines by the missing gradient energy, and vice versa.
#ifndef MONOCLE_FLOOR_DETECTION_FLOOR_APPEARANCE_MODEL_HPP
#define MONOCLE_FLOOR_DETECTION_FLOOR_APPEARANCE_MODEL_HPP

#include <opencv2/core.hpp>

namespace monocle::agents::floor_detection {

struct AppearanceModelSettings {
  int gray_bins;
  int texture_bins;
  int cell_size;      // working pixels
  double memory;      // 0 = current reference only
};

class FloorAppearanceModel {
 public:
  explicit FloorAppearanceModel(const AppearanceModelSettings& settings);

  // Computes the features of `gray`, blends the histogram of `reference`
  // into the floor model and back-projects it. Afterwards cell_likelihood()
  // holds, per cell, the mean floor likelihood in 0..1 (1 = the reference's
  // most common appearance).
  void update(const cv::Mat& gray, const cv::Rect& reference);

  [[nodiscard]] const cv::Mat& cell_likelihood() const noexcept { return cell_likelihood_; }
  [[nodiscard]] int cell_size() const noexcept { return settings_.cell_size; }

  // Forgets the learnt floor (e.g. after the camera stopped facing it).
  void reset() noexcept { has_model_ = false; }

 private:
  void compute_features(const cv::Mat& gray);

  AppearanceModelSettings settings_;
  // Reused buffers: nothing is allocated per frame once the size is stable.
  cv::Mat local_mean_;
  cv::Mat dx_, dy_, abs_dx_, abs_dy_, energy_;
  cv::Mat features_[2];
  cv::Mat reference_histogram_;
  cv::Mat model_;
  cv::Mat back_projection_;
  cv::Mat cell_likelihood_8u_;
  cv::Mat cell_likelihood_;
  bool has_model_ = false;
};

}  // namespace monocle::agents::floor_detection

#endif
