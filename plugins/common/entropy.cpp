#include "monocle/plugins/common/entropy.hpp"

#include <opencv2/imgproc.hpp>

#include <array>
#include <cmath>
#include <stdexcept>

namespace monocle::plugins::common {

double shannon_entropy_bits(const cv::Mat& histogram) {
  CV_Assert(histogram.depth() == CV_32F && histogram.isContinuous());
  const double total = cv::sum(histogram)[0];
  if (total <= 0.0) return 0.0;
  double entropy = 0.0;
  const auto* counts = histogram.ptr<float>();
  const size_t count = histogram.total() * static_cast<size_t>(histogram.channels());
  for (size_t i = 0; i < count; ++i) {
    if (counts[i] <= 0.0F) continue;
    const double p = static_cast<double>(counts[i]) / total;
    entropy -= p * std::log2(p);
  }
  return entropy;
}

GrayEntropy::GrayEntropy(int bins) : bins_(bins) {
  if (bins < 2 || bins > 256) throw std::invalid_argument("histogram bins must be in 2..256");
}

double GrayEntropy::bits(const cv::Mat& gray) {
  CV_Assert(gray.type() == CV_8UC1);
  if (gray.empty()) return 0.0;
  const std::array<int, 1> channels = {0};
  const std::array<int, 1> sizes = {bins_};
  const std::array<float, 2> range = {0.0F, 256.0F};
  std::array<const float*, 1> ranges = {range.data()};
  cv::calcHist(&gray, 1, channels.data(), cv::noArray(), histogram_, 1, sizes.data(),
               ranges.data());
  return shannon_entropy_bits(histogram_);
}

}  // namespace monocle::plugins::common
