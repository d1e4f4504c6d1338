// Frames from a folder of images in natural name order, timed by --fps.
//
// An image that does not decode, or whose size differs from the first, ends
// the stream with an error naming it: skipping it would shift every later
// frame number against labels.csv and the IMU track, which is worse than
// stopping where the problem is.
#include "frame_source_detail.hpp"

#include "monocle/base/diagnostics.hpp"

#include <spdlog/spdlog.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <fstream>
#include <system_error>

namespace monocle::detail {
namespace {

// Reads the whole file into `bytes`, keeping its capacity between calls.
bool read_bytes(const std::filesystem::path& file, std::vector<uchar>& bytes, std::string& why) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) {
    why = "cannot be read";
    return false;
  }
  const std::streamoff size = in.tellg();
  if (size <= 0) {
    why = "is empty";
    return false;
  }
  bytes.resize(static_cast<size_t>(size));
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), size)) {
    why = "cannot be read to the end";
    return false;
  }
  return true;
}

class ImageFolderSource final : public FrameSource {
 public:
  ImageFolderSource(std::filesystem::path folder, std::vector<std::filesystem::path> images,
                    double fps)
      : folder_(std::move(folder)), images_(std::move(images)), fps_(fps) {}

  // Decodes image `index` into decoded_; false with `why` when it cannot.
  bool decode(size_t index, std::string& why) {
    if (!read_bytes(images_[index], bytes_, why)) return false;
    // imdecode leaves its destination untouched when no decoder recognises
    // the bytes, which would silently repeat the previous frame; the
    // signature check turns that case into an error first. (A recognised file
    // whose data is corrupt comes back empty and is caught below.)
    if (!cv::haveImageReader(images_[index].string())) {
      why = "is not an image OpenCV can decode (unknown or damaged file signature)";
      return false;
    }
    try {
      // IMREAD_UNCHANGED keeps gray images gray (no BGR round trip) and lets
      // FramePlanes bring 16-bit and alpha images to 8-bit on its own terms.
      cv::imdecode(bytes_, cv::IMREAD_UNCHANGED, &decoded_);
    } catch (const cv::Exception& error) {
      why = std::string("decoder error: ") + error.what();
      return false;
    }
    if (decoded_.empty()) {
      why = "is not a decodable image (corrupt, or a format this OpenCV cannot read)";
      return false;
    }
    return true;
  }

  void prime() {
    std::string why;
    if (!decode(0, why)) throw InputError({Diagnostic{images_[0], {}, "first image " + why}});
    first_size_ = decoded_.size();
    primed_ = true;
  }

  bool next(CapturedFrame& frame) override {
    if (ended_) return false;
    if (position_ >= images_.size()) {
      ended_ = true;
      spdlog::info("{}: end of folder after {} images", folder_.string(), position_);
      return false;
    }
    std::string why;
    if (!primed_ && !decode(position_, why)) return fail_stream(why);
    primed_ = false;
    if (decoded_.size() != first_size_) {
      return fail_stream("is " + size_text(decoded_) + " but the folder started at " +
                         std::to_string(first_size_.width) + "x" +
                         std::to_string(first_size_.height) +
                         "; every image of a clip must have the same size");
    }
    if (!planes_.assign(decoded_, frame, why)) return fail_stream(why);
    frame.sequence = position_;
    frame.timestamp_s = static_cast<double>(position_) / fps_;
    ++position_;
    return true;
  }

  [[nodiscard]] SourceKind kind() const noexcept override { return SourceKind::image_folder; }

  [[nodiscard]] std::string describe() const override {
    return "image folder " + folder_.string() + " (" + std::to_string(images_.size()) +
           " images, " + std::to_string(first_size_.width) + "x" +
           std::to_string(first_size_.height) + ", " + fps_text(fps_) + ")";
  }

  [[nodiscard]] double nominal_fps() const noexcept override { return fps_; }
  [[nodiscard]] std::optional<uint64_t> expected_frames() const override { return images_.size(); }
  [[nodiscard]] std::optional<std::string> failure() const override { return failure_; }

 private:
  bool fail_stream(const std::string& why) {
    ended_ = true;
    failure_ = images_[position_].string() + ": " + why + " (frame " + std::to_string(position_) +
               "); stopping here so frame numbers stay aligned";
    spdlog::error("{}", *failure_);
    return false;
  }

  std::filesystem::path folder_;
  std::vector<std::filesystem::path> images_;
  double fps_;
  std::vector<uchar> bytes_;  // encoded file, capacity kept between images
  cv::Mat decoded_;           // imdecode reuses it while the size stays the same
  FramePlanes planes_;
  cv::Size first_size_;
  size_t position_ = 0;
  bool primed_ = false;
  bool ended_ = false;
  std::optional<std::string> failure_;
};

}  // namespace

std::unique_ptr<FrameSource> open_image_folder(const std::filesystem::path& folder,
                                               const SourceOptions& options) {
  Diagnostics problems;
  std::vector<std::filesystem::path> images = list_images(folder);
  if (images.empty()) {
    problems.push_back({folder,
                        {},
                        "folder holds no images (png, jpg, bmp, tif, webp, pgm, ...); "
                        "point --source at the folder with the frames"});
  }
  if (!options.fps) {
    problems.push_back({folder,
                        {},
                        "a folder of images has no timing of its own; pass --fps "
                        "with the rate the images were taken at (e.g. --fps 10)"});
  }
  if (!problems.empty()) throw InputError(std::move(problems));

  auto source = std::make_unique<ImageFolderSource>(folder, std::move(images), *options.fps);
  source->prime();
  return source;
}

}  // namespace monocle::detail
