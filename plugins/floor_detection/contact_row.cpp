#include "contact_row.hpp"

#include <algorithm>
#include <vector>

namespace monocle::agents::floor_detection {

int refine_contact_row(const cv::Mat& image, const ContactSearch& search) {
  std::vector<cv::Vec3f> means;
  return refine_contact_row(image, search, means);
}

int refine_contact_row(const cv::Mat& image, const ContactSearch& search,
                       std::vector<cv::Vec3f>& means) {
  const int left = std::clamp(search.left, 0, image.cols);
  const int right = std::clamp(search.right, left, image.cols);
  if (right <= left || search.half_window < 1) return search.coarse_row;
  const int channels = image.channels();
  const int first = std::max(0, search.coarse_row - search.above - search.half_window);
  const int last = std::min(image.rows, search.coarse_row + search.below + search.half_window);
  if (last - first < 2 * search.half_window) return search.coarse_row;
  // Mean colour of each row over the columns.
  means.assign(static_cast<size_t>(last - first), cv::Vec3f(0.0F, 0.0F, 0.0F));
  for (int y = first; y < last; ++y) {
    cv::Vec3f sum(0.0F, 0.0F, 0.0F);
    const auto* row = image.ptr<uint8_t>(y);
    for (int x = left; x < right; ++x) {
      for (int c = 0; c < std::min(channels, 3); ++c) {
        sum[c] += static_cast<float>(row[x * channels + c]);
      }
    }
    means[static_cast<size_t>(y) - static_cast<size_t>(first)] =
        sum / static_cast<float>(right - left);
  }
  int best_row = search.coarse_row;
  float best_step = 0.0F;
  const int k = search.half_window;
  for (int y = std::max(first + k, search.coarse_row - search.above);
       y <= std::min(last - k, search.coarse_row + search.below); ++y) {
    cv::Vec3f above(0.0F, 0.0F, 0.0F);
    cv::Vec3f below(0.0F, 0.0F, 0.0F);
    for (int i = 0; i < k; ++i) {
      // Rows first .. last of the search band, from the one above y upwards
      // and from y downwards (y - k >= first and y + k <= last + 1).
      const int row_above = y - first - 1 - i;
      const int row_below = y - first + i;
      above += means[static_cast<size_t>(row_above)];
      below += means[static_cast<size_t>(row_below)];
    }
    const float step = static_cast<float>(cv::norm(above - below)) / static_cast<float>(k);
    if (step > best_step) {
      best_step = step;
      best_row = y;
    }
  }
  return best_row;
}

}  // namespace monocle::agents::floor_detection
