// The gray frames of a video, for the benchmarks that time one step of the
// pipeline on real pictures: each frame decoded, made gray and scaled.
#ifndef MONOCLE_BENCH_CLIP_FRAMES_HPP
#define MONOCLE_BENCH_CLIP_FRAMES_HPP

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cstdlib>
#include <string>
#include <vector>

namespace monocle::bench {

// Every frame of `video` in gray, scaled to `size` with `interpolation`; a
// height of 0 keeps the frame's aspect ratio. Exits with status 2, naming
// `program` and the file, when the video cannot be opened.
inline std::vector<cv::Mat> gray_frames(const std::string& program, const std::string& video,
                                        cv::Size size, int interpolation) {
  cv::VideoCapture capture(video);
  if (!capture.isOpened()) {
    fmt::print(stderr, "{}: cannot open {}\n", program, video);
    std::exit(2);
  }
  std::vector<cv::Mat> frames;
  cv::Mat decoded;
  cv::Mat gray;
  while (capture.read(decoded)) {
    cv::cvtColor(decoded, gray, cv::COLOR_BGR2GRAY);
    const cv::Size scaled_size(size.width,
                               size.height > 0 ? size.height : gray.rows * size.width / gray.cols);
    cv::Mat scaled;
    cv::resize(gray, scaled, scaled_size, 0, 0, interpolation);
    frames.push_back(std::move(scaled));
  }
  return frames;
}

}  // namespace monocle::bench

#endif
