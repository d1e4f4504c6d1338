// What the media module (core/media) hands the view role: OpenCV's video
// writer and picture codecs (videoio, imgcodecs), kept out of the host so
// that commands that draw nothing do not load them. Internal to one build of
// monocle, not an ABI: the module and the host share this header.
#ifndef MONOCLE_VIEW_SRC_MEDIA_PICTURES_HPP
#define MONOCLE_VIEW_SRC_MEDIA_PICTURES_HPP

#include <opencv2/core.hpp>

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace monocle::view_detail {

// A video file being written (cv::VideoWriter through FFmpeg).
class VideoFileWriter {
 public:
  VideoFileWriter() = default;
  VideoFileWriter(const VideoFileWriter&) = delete;
  VideoFileWriter& operator=(const VideoFileWriter&) = delete;
  VideoFileWriter(VideoFileWriter&&) = delete;
  VideoFileWriter& operator=(VideoFileWriter&&) = delete;
  virtual ~VideoFileWriter() = default;

  // Starts `file` for BGR frames of `size` at `fps` with the codec `fourcc`;
  // false when it cannot (the reason is logged at debug level).
  virtual bool open(const std::filesystem::path& file, int fourcc, double fps, cv::Size size) = 0;
  [[nodiscard]] virtual bool is_open() const = 0;
  virtual void write(const cv::Mat& frame) = 0;
  // Finishes the file.
  virtual void release() = 0;
};

struct MediaPictures {
  std::size_t mat_size = sizeof(cv::Mat);
  std::unique_ptr<VideoFileWriter> (*video_writer)() = nullptr;
  // The frames a video file holds as its container counts them; none when
  // it cannot be read.
  std::optional<double> (*video_frames)(const std::filesystem::path&) = nullptr;
  // cv::imwrite and cv::imencode.
  bool (*write_picture)(const std::filesystem::path&, const cv::Mat&,
                        const std::vector<int>&) = nullptr;
  bool (*encode_picture)(const std::string&, const cv::Mat&, std::vector<unsigned char>&,
                         const std::vector<int>&) = nullptr;
};

// The module's one function for the view role: extern "C" const
// MediaPictures* monocle_media_pictures().
inline constexpr const char* kMediaPicturesSymbol = "monocle_media_pictures";

// The module's table, loading the module on first use (host side,
// picture_files.cpp). Throws InputError naming the module's file when it
// cannot be loaded.
const MediaPictures& media_pictures();

}  // namespace monocle::view_detail

#endif
