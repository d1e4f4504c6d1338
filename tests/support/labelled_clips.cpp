#include "labelled_clips.hpp"

#include "host_process.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <string>

namespace monocle::test {

void write_dark_bright_video(const std::filesystem::path& file,
                             const std::function<bool(int)>& dark) {
  cv::VideoWriter writer(file.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0,
                         cv::Size(64, 48));
  ASSERT_TRUE(writer.isOpened()) << file;
  for (int i = 0; i < kLabelledClipFrames; ++i) {
    writer.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(dark(i) ? 30 : 200)));
  }
}

void write_obstacle_labels(const std::filesystem::path& file,
                           const std::function<int(int)>& obstacle) {
  std::string text = "frame,obstacle,distance_m,ttc_s\n";
  for (int i = 0; i < kLabelledClipFrames; ++i) {
    text += std::to_string(i) + "," + std::to_string(obstacle(i)) + ",,\n";
  }
  write_text(file, text);
}

}  // namespace monocle::test
