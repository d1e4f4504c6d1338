#include "cell_descriptors.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace monocle::agents::floor_detection {

namespace {

// A 3x3 Sobel answers 8 for a ramp of one gray level per pixel.
constexpr float kSobelGain = 8.0F;

// Octave of a gradient magnitude above the flat level: bin 0 = flat, bin k
// = [flat * 2^(k-1), flat * 2^k), the last bin open-ended. Octaves because
// texture strength spans orders of magnitude (sensor noise to ink edges).
int gradient_octave(float magnitude, float flat, int bins) noexcept {
  if (magnitude < flat) return 0;
  const int octave = 1 + static_cast<int>(std::log2(magnitude / flat));
  return std::min(bins - 1, octave);
}

}  // namespace

CellDescriptors::CellDescriptors(const DescriptorSettings& settings) : settings_(settings) {}

void CellDescriptors::compute(const cv::Mat& gray, const cv::Mat& hsv) {
  const int cell = settings_.cell_size;
  grid_ = cv::Size(std::max(1, gray.cols / cell), std::max(1, gray.rows / cell));

  const int gray_bins = settings_.gray_bins;
  const int gradient_bins = settings_.gradient_bins;
  descriptors_.create(grid_.area(), length(), CV_32F);
  descriptors_.setTo(0.0F);
  const float flat = static_cast<float>(settings_.flat_gradient) * kSobelGain;
  const float pixel_weight = 1.0F / static_cast<float>(cell * cell);
  const float bins_per_level = static_cast<float>(gray_bins) / 256.0F;
  // Shading (light falloff, vignetting) is removed before binning: gray is
  // divided by its large-scale blur, so the far, dimmer floor bins like the
  // near floor, while anything darker or brighter than its surroundings at
  // the scale of an object keeps its difference.
  const cv::Mat* levels = &gray;
  if (settings_.shading_sigma > 0.0) {
    // Blurred at cell resolution and interpolated back: shading varies
    // slowly, and a full-resolution Gaussian this wide would cost ~100x more.
    cv::resize(gray, coarse_, grid_, 0.0, 0.0, cv::INTER_AREA);
    const double sigma = settings_.shading_sigma * grid_.width;
    cv::GaussianBlur(coarse_, coarse_, cv::Size(), sigma, sigma, cv::BORDER_REPLICATE);
    cv::resize(coarse_, shading_, gray.size(), 0.0, 0.0, cv::INTER_LINEAR);
    // Scaled to the frame's mean: a camera's auto-exposure follows the
    // scene, and the flat level is a gray-level step just above the sensor
    // noise. A light step therefore shifts the histograms; the memory copes
    // with it (floor_exemplar_model.hpp) and the confidence says so.
    const double overall = cv::mean(gray)[0];
    cv::divide(gray, shading_, normalised_, overall, CV_8U);
    levels = &normalised_;
  }
  // Gradients of the shading-free image: a dimmer light lowers every
  // gradient of the floor, which would shift its gradient octaves and make
  // the remembered floor look unlike the floor now.
  cv::Sobel(*levels, dx_, CV_32F, 1, 0);
  cv::Sobel(*levels, dy_, CV_32F, 0, 1);
  cv::magnitude(dx_, dy_, magnitude_);
  const int rows = std::min(gray.rows, grid_.height * cell);
  const int cols = std::min(gray.cols, grid_.width * cell);
  for (int y = 0; y < rows; ++y) {
    const auto* level = levels->ptr<uint8_t>(y);
    const auto* strength = magnitude_.ptr<float>(y);
    const int cell_row = y / cell;
    for (int x = 0; x < cols; ++x) {
      auto* descriptor = descriptors_.ptr<float>(cell_row * grid_.width + x / cell);
      // Gray level soft-binned between the two nearest bin centres: a slight
      // shading change moves weight between bins gradually instead of
      // flipping a whole cell into the next bin.
      const float position = (static_cast<float>(level[x]) + 0.5F) * bins_per_level - 0.5F;
      const int lower = static_cast<int>(std::floor(position));
      const float upper_share = position - static_cast<float>(lower);
      descriptor[std::clamp(lower, 0, gray_bins - 1)] += (1.0F - upper_share) * pixel_weight;
      descriptor[std::clamp(lower + 1, 0, gray_bins - 1)] += upper_share * pixel_weight;
      descriptor[gray_bins + gradient_octave(strength[x], flat, gradient_bins)] += pixel_weight;
    }
  }
  if (settings_.hue_bins > 0) add_hue(hsv, rows, cols);
  if (settings_.pooling) pool_neighbours();
}

void CellDescriptors::add_hue(const cv::Mat& hsv, int rows, int cols) {
  // Saturation (0..255) below which a pixel has no hue to speak of, and
  // above which it counts fully: a ramp, so faint tints change gradually.
  constexpr float kGraySaturation = 25.0F;
  constexpr float kFullSaturation = 70.0F;
  const int cell = settings_.cell_size;
  const int hue_bins = settings_.hue_bins;
  const int offset = settings_.gray_bins + settings_.gradient_bins;
  const float pixel_weight = 1.0F / static_cast<float>(cell * cell);
  const float bins_per_hue = static_cast<float>(hue_bins) / 180.0F;  // OpenCV: 0..179
  for (int y = 0; y < rows; ++y) {
    const auto* pixel = hsv.empty() ? nullptr : hsv.ptr<cv::Vec3b>(y);
    const int cell_row = y / cell;
    for (int x = 0; x < cols; ++x) {
      float* hue = descriptors_.ptr<float>(cell_row * grid_.width + x / cell) + offset;
      const float saturation = pixel != nullptr ? static_cast<float>(pixel[x][1]) : 0.0F;
      const float chroma = std::clamp(
          (saturation - kGraySaturation) / (kFullSaturation - kGraySaturation), 0.0F, 1.0F);
      hue[hue_bins] += (1.0F - chroma) * pixel_weight;
      if (chroma <= 0.0F) continue;
      const float position = (static_cast<float>(pixel[x][0]) + 0.5F) * bins_per_hue - 0.5F;
      const int lower = static_cast<int>(std::floor(position));
      const float upper_share = position - static_cast<float>(lower);
      hue[(lower + hue_bins) % hue_bins] += chroma * (1.0F - upper_share) * pixel_weight;
      hue[(lower + 1 + hue_bins) % hue_bins] += chroma * upper_share * pixel_weight;
    }
  }
}

void CellDescriptors::pool_neighbours() {
  // Each cell's histograms averaged with its 8 neighbours (3x3, clipped at
  // the border): a pattern coarser than one cell (tile grout, poster ink
  // strokes) then gives every cell the same mix, wherever the cell grid
  // happens to cut it, while an object a few cells wide keeps its own.
  descriptors_.copyTo(pooled_);
  for (int cy = 0; cy < grid_.height; ++cy) {
    for (int cx = 0; cx < grid_.width; ++cx) {
      auto* out = pooled_.ptr<float>(cy * grid_.width + cx);
      std::fill(out, out + descriptors_.cols, 0.0F);
      int count = 0;
      for (int ny = std::max(0, cy - 1); ny <= std::min(grid_.height - 1, cy + 1); ++ny) {
        for (int nx = std::max(0, cx - 1); nx <= std::min(grid_.width - 1, cx + 1); ++nx) {
          const float* in = descriptors_.ptr<float>(ny * grid_.width + nx);
          for (int i = 0; i < descriptors_.cols; ++i) out[i] += in[i];
          ++count;
        }
      }
      for (int i = 0; i < descriptors_.cols; ++i) out[i] /= static_cast<float>(count);
    }
  }
  std::swap(descriptors_, pooled_);
}

float chi_square_distance(const float* a, const float* b, int length) noexcept {
  float sum = 0.0F;
  for (int i = 0; i < length; ++i) {
    const float total = a[i] + b[i];
    if (total > 0.0F) {
      const float difference = a[i] - b[i];
      sum += difference * difference / total;
    }
  }
  return sum;
}

}  // namespace monocle::agents::floor_detection
