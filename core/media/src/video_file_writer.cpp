// The overlay's video writer and its read-back (view's media_pictures.hpp).
#include "media_tables.hpp"

#include <spdlog/spdlog.h>
#include <opencv2/videoio.hpp>

namespace monocle::media {
namespace {

class OpenCvVideoWriter final : public view_detail::VideoFileWriter {
 public:
  bool open(const std::filesystem::path& file, int fourcc, double fps, cv::Size size) override {
    try {
      return writer_.open(file.string(), cv::CAP_FFMPEG, fourcc, fps, size, true) &&
             writer_.isOpened();
    } catch (const cv::Exception& error) {
      spdlog::debug("overlay: {}: {}", file.string(), error.what());
      return false;
    }
  }
  [[nodiscard]] bool is_open() const override { return writer_.isOpened(); }
  void write(const cv::Mat& frame) override { writer_.write(frame); }
  void release() override { writer_.release(); }

 private:
  cv::VideoWriter writer_;
};

}  // namespace

std::unique_ptr<view_detail::VideoFileWriter> make_video_writer() {
  return std::make_unique<OpenCvVideoWriter>();
}

std::optional<double> video_frames(const std::filesystem::path& file) {
  cv::VideoCapture written;
  try {
    written.open(file.string(), cv::CAP_FFMPEG);
  } catch (const cv::Exception& error) {
    spdlog::debug("overlay: reading {} back: {}", file.string(), error.what());
  }
  if (!written.isOpened()) return std::nullopt;
  return written.get(cv::CAP_PROP_FRAME_COUNT);
}

}  // namespace monocle::media
