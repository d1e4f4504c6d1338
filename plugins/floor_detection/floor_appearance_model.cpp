#include "floor_appearance_model.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace monocle::agents::floor_detection {

namespace {

// Features are averaged over this window: a pixel alone says nothing about
// texture, and averaging is what makes "smooth dark" differ from "dark ink".
constexpr int kFeatureWindow = 5;
// Gradient energy is clipped here before binning: above it, every value
// means "strong texture" (calcHist would otherwise drop out-of-range values).
constexpr double kEnergyCeiling = 96.0;

}  // namespace

FloorAppearanceModel::FloorAppearanceModel(const AppearanceModelSettings& settings)
    : settings_(settings) {}

void FloorAppearanceModel::compute_features(const cv::Mat& gray) {
  const cv::Size window(kFeatureWindow, kFeatureWindow);
  cv::blur(gray, local_mean_, window);
  cv::Sobel(gray, dx_, CV_16S, 1, 0);
  cv::Sobel(gray, dy_, CV_16S, 0, 1);
  cv::convertScaleAbs(dx_, abs_dx_, 0.25);
  cv::convertScaleAbs(dy_, abs_dy_, 0.25);
  cv::add(abs_dx_, abs_dy_, energy_);
  cv::blur(energy_, energy_, window);
  cv::min(energy_, kEnergyCeiling - 1.0, energy_);
  features_[0] = local_mean_;
  features_[1] = energy_;
}

void FloorAppearanceModel::update(const cv::Mat& gray, const cv::Rect& reference) {
  compute_features(gray);
  const int channels[] = {0, 1};
  const int sizes[] = {settings_.gray_bins, settings_.texture_bins};
  const float gray_range[] = {0.0F, 256.0F};
  const float energy_range[] = {0.0F, static_cast<float>(kEnergyCeiling)};
  const float* ranges[] = {gray_range, energy_range};

  // Histogram of the reference region only: views of the feature planes.
  const cv::Mat reference_features[] = {features_[0](reference), features_[1](reference)};
  cv::calcHist(reference_features, 2, channels, cv::noArray(), reference_histogram_, 2, sizes,
               ranges);
  // Spread each count to its neighbouring bins: the far floor is a little
  // darker (light falloff) and its texture a little finer (perspective) than
  // the strip ahead, and must still match it.
  cv::GaussianBlur(reference_histogram_, reference_histogram_, cv::Size(3, 3), 0.0, 0.0,
                   cv::BORDER_CONSTANT);
  cv::normalize(reference_histogram_, reference_histogram_, 1.0, 0.0, cv::NORM_L1);
  if (!has_model_ || settings_.memory <= 0.0) {
    reference_histogram_.copyTo(model_);
    has_model_ = true;
  } else {
    cv::addWeighted(model_, settings_.memory, reference_histogram_, 1.0 - settings_.memory, 0.0,
                    model_);
  }

  // Back-project with the most common appearance scaled to 255.
  double peak = 0.0;
  cv::minMaxLoc(model_, nullptr, &peak);
  cv::calcBackProject(features_, 2, channels, model_, back_projection_, ranges,
                      peak > 0.0 ? 255.0 / peak : 0.0);
  const cv::Size cells(std::max(1, gray.cols / settings_.cell_size),
                       std::max(1, gray.rows / settings_.cell_size));
  cv::resize(back_projection_, cell_likelihood_8u_, cells, 0.0, 0.0, cv::INTER_AREA);
  cell_likelihood_8u_.convertTo(cell_likelihood_, CV_32F, 1.0 / 255.0);
}

}  // namespace monocle::agents::floor_detection
