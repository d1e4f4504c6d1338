// The host's small gray image: OpenCV's area resize (sdk::reduce_by, what the
// host called before) against the host's own reduction (reduce_gray_by), on
// the gray frames of a clip scaled to each size, interleaved, several
// repetitions. Prints the median time per frame of each, their ratio, and
// whether the bytes agree on every frame.
//
//   bench_gray_reduction [video] [repetitions]
//
// Defaults: the bundled sample and 15 repetitions over all of its frames, at
// 640x480 (factor 4) and 1280x720 (factor 8), the factors the host uses there.
#include "bench_stats.hpp"
#include "clip_frames.hpp"

#include "monocle/run/gray_reduction.hpp"

#include <monocle/agent_abi.h>
#include <monocle/sdk/small_gray.hpp>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <string>
#include <vector>

namespace {

// Each frame of `frames` reduced into its slot of `outputs`, timed.
template <typename Reduce>
double microseconds_per_frame(const std::vector<cv::Mat>& frames, Reduce&& reduce,
                              std::vector<cv::Mat>& outputs) {
  return monocle::bench::microseconds_per(frames.size(), [&] {
    for (size_t i = 0; i < frames.size(); ++i) reduce(frames[i], outputs[i]);
  });
}

}  // namespace

int main(int argc, char** argv) {
  const std::string video =
      argc > 1 ? argv[1] : std::string(MONOCLE_SOURCE_DIR) + "/tests/data/sample/video.avi";
  const int repetitions = argc > 2 ? std::atoi(argv[2]) : 15;
  cv::setNumThreads(1);  // the host's call, not OpenCV's thread pool
  fmt::print("{}, {} interleaved repetitions, median per frame\n", video, repetitions);
  fmt::print(
      "| size | factor | OpenCV area resize, us | host's reduction, us | ratio | bytes "
      "equal |\n|---|---|---|---|---|---|\n");
  for (const cv::Size size : {cv::Size(640, 480), cv::Size(1280, 720)}) {
    const std::vector<cv::Mat> frames =
        monocle::bench::gray_frames("bench_gray_reduction", video, size, cv::INTER_LINEAR);
    if (frames.empty()) return 2;
    const int factor = monocle::sdk::reduction_factor(size.width, MONOCLE_SMALL_GRAY_WIDTH);
    std::vector<cv::Mat> theirs(frames.size());
    std::vector<cv::Mat> ours(frames.size());
    std::vector<double> opencv_us;
    std::vector<double> host_us;
    for (int i = 0; i < repetitions; ++i) {
      opencv_us.push_back(microseconds_per_frame(
          frames,
          [factor](const cv::Mat& frame, cv::Mat& out) {
            monocle::sdk::reduce_by(frame, factor, out);
          },
          theirs));
      host_us.push_back(microseconds_per_frame(
          frames,
          [factor](const cv::Mat& frame, cv::Mat& out) {
            monocle::reduce_gray_by(frame, factor, out);
          },
          ours));
    }
    bool equal = true;
    for (size_t i = 0; i < frames.size(); ++i) {
      equal = equal && cv::countNonZero(theirs[i] != ours[i]) == 0;
    }
    const double opencv = monocle::bench::median(opencv_us);
    const double host = monocle::bench::median(host_us);
    fmt::print("| {}x{} | {} | {:.1f} | {:.1f} | {:.2f} | {} |\n", size.width, size.height, factor,
               opencv, host, host / opencv, equal ? "yes" : "NO");
  }
  return 0;
}
