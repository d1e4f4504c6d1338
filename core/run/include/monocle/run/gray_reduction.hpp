// The host's small gray image (ABI revision 4), reduced once a frame for
// every agent that reads it.
#ifndef MONOCLE_RUN_GRAY_REDUCTION_HPP
#define MONOCLE_RUN_GRAY_REDUCTION_HPP

#include <opencv2/core.hpp>

namespace monocle {

// [host-main] Area-averages `source` over factor x factor blocks into `out`
// (reused when its size and type already match): the same size and bytes as
// sdk::reduce_by, so an agent that reduces the gray plane itself gets the
// pixels the host gives. 8-bit gray that factor 4, 8 or 16 divides takes a
// path of its own, 2.5 to 4 times faster than OpenCV's (see the .cpp); any
// other image or factor goes to sdk::reduce_by. `out` may be `source`.
void reduce_gray_by(const cv::Mat& source, int factor, cv::Mat& out);

}  // namespace monocle

#endif
