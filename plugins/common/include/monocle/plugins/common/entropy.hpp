// Shannon entropy of gray-level histograms, the appearance-variation cue of
// the paper (section 5) shared by the appearance and floor agents.
#ifndef MONOCLE_PLUGINS_COMMON_ENTROPY_HPP
#define MONOCLE_PLUGINS_COMMON_ENTROPY_HPP

#include <opencv2/core.hpp>

namespace monocle::plugins::common {

// Entropy in bits of a histogram of non-negative counts (any shape, CV_32F).
// An empty histogram has entropy 0.
[[nodiscard]] double shannon_entropy_bits(const cv::Mat& histogram);

// Computes gray-level histograms with a fixed bin count into a reused buffer,
// so calling it per frame and per cell allocates nothing after the first call.
class GrayEntropy {
 public:
  explicit GrayEntropy(int bins);

  // Entropy in bits of the 8-bit gray image `gray` (a ROI view is fine),
  // with `bins` equal-width bins over 0..255. At most log2(bins).
  [[nodiscard]] double bits(const cv::Mat& gray);

  [[nodiscard]] int bins() const noexcept { return bins_; }

 private:
  int bins_;
  cv::Mat histogram_;
};

}  // namespace monocle::plugins::common

#endif
