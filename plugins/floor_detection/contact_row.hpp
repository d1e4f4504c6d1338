// The row where an obstacle meets the floor, to the pixel: the cell grid
// places it only to within a cell (at a level camera 2.5 m ahead one cell
// row is a quarter of the distance), so the strongest step of the mean
// colour of the rows, over the blocked cell's columns and near its bottom
// edge, refines it.
#ifndef MONOCLE_FLOOR_DETECTION_CONTACT_ROW_HPP
#define MONOCLE_FLOOR_DETECTION_CONTACT_ROW_HPP

#include <opencv2/core.hpp>

#include <vector>

namespace monocle::agents::floor_detection {

struct ContactSearch {
  int left = 0;  // working columns [left, right)
  int right = 0;
  int coarse_row = 0;   // the blocked cell's bottom edge, working rows
  int above = 0;        // rows searched above it
  int below = 0;        // and below it
  int half_window = 1;  // rows averaged on each side of a candidate step
};

// The working row (the first floor row below the step) with the strongest
// step between the mean colours of `half_window` rows above and below it;
// the coarse row when the image offers no step. `image` CV_8UC1 or CV_8UC3.
[[nodiscard]] int refine_contact_row(const cv::Mat& image, const ContactSearch& search);
// The same with the rows' mean colours kept in `means` (reused).
[[nodiscard]] int refine_contact_row(const cv::Mat& image, const ContactSearch& search,
                                     std::vector<cv::Vec3f>& means);

}  // namespace monocle::agents::floor_detection

#endif
