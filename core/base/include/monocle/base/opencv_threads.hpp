// host.opencv_threads applied to a process: the host's own, and each agent
// runner's (isolation: process), so an agent's OpenCV calls run the same way
// in and out of process. Process-wide in OpenCV: call it before any agent
// runs. Header-only, so base itself links no OpenCV.
#ifndef MONOCLE_BASE_OPENCV_THREADS_HPP
#define MONOCLE_BASE_OPENCV_THREADS_HPP

#include <opencv2/core/utility.hpp>

namespace monocle {

// `threads` as the ontology states it: 1 keeps each OpenCV call on the
// calling agent's worker, N gives it N threads, 0 OpenCV's own default
// (which cv::setNumThreads spells as a negative count).
inline void apply_opencv_threads(int threads) {
  cv::setNumThreads(threads == 0 ? -1 : threads);
}

}  // namespace monocle

#endif
