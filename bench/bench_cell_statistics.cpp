// appearance_variation's per-cell statistics: the per-cell OpenCV calls it
// used to make (cv::mean of the gray cell, cv::mean of its gradient and a
// calcHist entropy, for each of the 16 x 12 cells) against CellStatistics'
// one pass, on the same working images, interleaved, several repetitions.
// Prints the median time per frame of each and their ratio.
//
//   bench_cell_statistics [video] [working width] [repetitions]
//
// Defaults: the bundled sample, the agent's default working width (160 px)
// and 15 repetitions over all of the clip's frames.
#include "bench_stats.hpp"
#include "clip_frames.hpp"

#include "cell_statistics.hpp"
#include "low_variation_region.hpp"

#include <monocle/plugins/common/entropy.hpp>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <cstdlib>
#include <string>
#include <vector>

namespace {

namespace av = monocle::agents::appearance_variation;

constexpr int kColumns = 16;
constexpr int kRows = 12;
constexpr int kBins = 32;

struct WorkingFrame {
  cv::Mat gray;
  cv::Mat gradient;
};

std::vector<WorkingFrame> working_frames(const std::string& video, int width) {
  std::vector<WorkingFrame> frames;
  for (cv::Mat& gray :
       monocle::bench::gray_frames("bench_cell_statistics", video, {width, 0}, cv::INTER_AREA)) {
    WorkingFrame frame;
    frame.gray = std::move(gray);
    cv::Mat dx;
    cv::Mat dy;
    av::gradient_magnitude(frame.gray, dx, dy, frame.gradient);
    frames.push_back(std::move(frame));
  }
  return frames;
}

// What LowVariationRegionFinder::find computed per cell before.
double per_cell_calls(const std::vector<WorkingFrame>& frames,
                      const av::LowVariationRegionFinder& grid,
                      monocle::plugins::common::GrayEntropy& entropy) {
  double checksum = 0.0;
  for (const WorkingFrame& frame : frames) {
    for (int row = 0; row < kRows; ++row) {
      for (int column = 0; column < kColumns; ++column) {
        const cv::Rect cell = grid.cell_rect(frame.gray.size(), column, row);
        checksum += cv::mean(frame.gray(cell))[0] + cv::mean(frame.gradient(cell))[0] +
                    entropy.bits(frame.gray(cell));
      }
    }
  }
  return checksum;
}

double one_pass(const std::vector<WorkingFrame>& frames, av::CellStatistics& statistics) {
  double checksum = 0.0;
  for (const WorkingFrame& frame : frames) {
    statistics.compute(frame.gray, frame.gradient);
    for (int row = 0; row < kRows; ++row) {
      for (int column = 0; column < kColumns; ++column) {
        checksum += statistics.mean_gray(column, row) + statistics.mean_gradient(column, row) +
                    statistics.entropy_bits(column, row);
      }
    }
  }
  return checksum;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string video =
      argc > 1 ? argv[1] : std::string(MONOCLE_SOURCE_DIR) + "/tests/data/sample/video.avi";
  const int width = argc > 2 ? std::atoi(argv[2]) : 160;
  const int repetitions = argc > 3 ? std::atoi(argv[3]) : 15;
  cv::setNumThreads(1);  // the agents' calls, not OpenCV's thread pool
  const std::vector<WorkingFrame> frames = working_frames(video, width);
  if (frames.empty()) return 2;

  const av::LowVariationRegionFinder grid(kColumns, kRows, kBins, av::PlainCellRule{});
  monocle::plugins::common::GrayEntropy entropy(kBins);
  av::CellStatistics statistics(kColumns, kRows, kBins);
  std::vector<double> calls_us;
  std::vector<double> pass_us;
  double checksum = 0.0;
  for (int i = 0; i < repetitions; ++i) {
    calls_us.push_back(monocle::bench::microseconds_per(
        frames.size(), [&] { checksum += per_cell_calls(frames, grid, entropy); }));
    pass_us.push_back(monocle::bench::microseconds_per(
        frames.size(), [&] { checksum += one_pass(frames, statistics); }));
  }
  const double calls = monocle::bench::median(calls_us);
  const double pass = monocle::bench::median(pass_us);
  fmt::print("{} frames of {} at {}x{}, {}x{} cells, {} bins, {} interleaved repetitions\n",
             frames.size(), video, frames.front().gray.cols, frames.front().gray.rows, kColumns,
             kRows, kBins, repetitions);
  fmt::print("| per frame | per-cell OpenCV calls | one pass | ratio |\n|---|---|---|---|\n");
  fmt::print("| median us | {:.1f} | {:.1f} | {:.3f} |\n", calls, pass, pass / calls);
  fmt::print("(checksum {:.3f})\n", checksum);
  return 0;
}
