// Frames from a folder of images in natural name order, timed by --fps.
//
// An image that does not decode, or whose size differs from the first, ends
// the stream with an error naming it. With --skip-bad-frames it is left out
// instead, counted and warned about, and every frame keeps the number of its
// image in the folder, so labels.csv and the IMU track stay aligned.
#include "source_detail.hpp"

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

// Whether an image decodes straight to gray when the run needs no colour
// (SourceOptions::colour): a JPEG (its signature, SOI and the next marker),
// whose decoder hands out its luma plane as it is, without the chroma
// upsampling and colour conversion: a third less CPU than colour plus
// FramePlanes' conversion. OpenCV's other decoders make gray by decoding
// colour and converting it themselves: PNG, TIFF and WebP are no faster so,
// BMP and PNM slower (docs/performance.md); those decode as in colour.
bool decodes_to_gray(const std::vector<uchar>& bytes) {
  return bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF;
}

class ImageFolderSource final : public FrameSource {
 public:
  ImageFolderSource(std::filesystem::path folder, std::vector<std::filesystem::path> images,
                    double fps, bool skip_bad_frames, bool colour)
      : folder_(std::move(folder)),
        images_(std::move(images)),
        fps_(fps),
        skip_bad_frames_(skip_bad_frames),
        colour_(colour) {}

  // Decodes image `index` into decoded_; false with `why` when it cannot.
  bool decode(size_t index, std::string& why) {
    if (!read_bytes(images_[index], bytes_, why)) return false;
    // imdecode leaves its destination untouched when no decoder recognises
    // the bytes; the signature check turns that case into an error first.
    if (!cv::haveImageReader(images_[index].string())) {
      why = "is not an image OpenCV can decode (unknown or damaged file signature)";
      return false;
    }
    // It also leaves it untouched when the signature is fine but the header
    // behind it is not (a PNG with a garbage body): decoding into a buffer
    // of its own that starts empty makes that an empty result, never the
    // previous frame again. The copy into decoded_ keeps the pixel buffer
    // the same from frame to frame (frame_source.hpp), at a fraction of the
    // decoding's cost.
    scratch_.release();
    // IMREAD_UNCHANGED keeps gray images gray (no BGR round trip) and lets
    // FramePlanes bring 16-bit and alpha images to 8-bit on its own terms.
    // The orientation is ignored in gray as it is in colour (UNCHANGED):
    // the same picture either way, only without colour.
    const bool gray = !colour_ && decodes_to_gray(bytes_);
    const int flags =
        gray ? cv::IMREAD_GRAYSCALE | cv::IMREAD_IGNORE_ORIENTATION : cv::IMREAD_UNCHANGED;
    try {
      cv::imdecode(bytes_, flags, &scratch_);
    } catch (const cv::Exception& error) {
      why = std::string("decoder error: ") + error.what();
      return false;
    }
    if (scratch_.empty()) {
      why = "is not a decodable image (corrupt, or a format this OpenCV cannot read)";
      return false;
    }
    if (primed_size_ && scratch_.size() != first_size_) {
      why = "is " + size_text(scratch_) + " but the folder started at " +
            std::to_string(first_size_.width) + "x" + std::to_string(first_size_.height) +
            "; every image of a clip must have the same size";
      return false;
    }
    scratch_.copyTo(decoded_);
    decoded_gray_ = decoded_gray_ || gray;
    return true;
  }

  // Decodes the first image (the first that decodes, when skipping) so that a
  // folder that cannot start is an InputError before the run.
  void prime() {
    std::string why;
    while (!decode(position_, why)) {
      if (!skip_bad_frames_) {
        throw InputError({Diagnostic{images_[position_], {}, "first image " + why + advice()}});
      }
      skip(why);
      if (position_ >= images_.size()) {
        throw InputError({Diagnostic{folder_, {}, "no image of the folder decodes"}});
      }
    }
    first_size_ = decoded_.size();
    primed_size_ = true;
    primed_ = true;
  }

  bool next(CapturedFrame& frame) override {
    if (ended_) return false;
    std::string why;
    while (!load(frame, why)) {
      if (position_ >= images_.size()) {
        ended_ = true;
        spdlog::info("{}: end of folder after {} images", folder_.string(), position_);
        return false;
      }
      if (!skip_bad_frames_) return fail_stream(why);
      skip(why);
    }
    frame.sequence = position_;
    frame.timestamp_s = static_cast<double>(position_) / fps_;
    ++position_;
    return true;
  }

  // A stale frame of a --realtime folder is not read at all.
  std::optional<double> skip_next() override {
    if (ended_ || position_ >= images_.size()) return std::nullopt;
    primed_ = false;
    const double timestamp_s = static_cast<double>(position_) / fps_;
    ++position_;
    return timestamp_s;
  }

  [[nodiscard]] SourceKind kind() const noexcept override { return SourceKind::image_folder; }

  [[nodiscard]] std::string describe() const override {
    return "image folder " + folder_.string() + " (" + std::to_string(images_.size()) +
           " images, " + std::to_string(first_size_.width) + "x" +
           std::to_string(first_size_.height) + ", " + fps_text(fps_) +
           (decoded_gray_ ? ", decoded to gray" : "") + ")";
  }

  [[nodiscard]] double nominal_fps() const noexcept override { return fps_; }
  [[nodiscard]] std::optional<uint64_t> expected_frames() const override { return images_.size(); }
  [[nodiscard]] std::optional<std::string> failure() const override { return failure_; }
  [[nodiscard]] uint64_t skipped_frames() const override { return skipped_; }
  void detach_buffers() override {
    if (!primed_) decoded_.release();  // a primed frame is not handed out yet
    planes_.detach();
  }

 private:
  // The image at position_ as frame; false with an empty `why` past the
  // last image, with the reason when that image is bad.
  bool load(CapturedFrame& frame, std::string& why) {
    why.clear();
    if (position_ >= images_.size()) return false;
    if (!primed_ && !decode(position_, why)) return false;
    primed_ = false;
    return planes_.assign(decoded_, frame, why);
  }

  [[nodiscard]] static std::string advice() {
    return "; replace or remove the image, or pass --skip-bad-frames to leave such images out";
  }

  void skip(const std::string& why) {
    spdlog::warn("{}: {} (frame {}); skipped (--skip-bad-frames)", images_[position_].string(), why,
                 position_);
    ++skipped_;
    ++position_;
  }

  bool fail_stream(const std::string& why) {
    ended_ = true;
    failure_ = images_[position_].string() + ": " + why + " (frame " + std::to_string(position_) +
               ")" + advice();
    spdlog::error("{}", *failure_);
    return false;
  }

  std::filesystem::path folder_;
  std::vector<std::filesystem::path> images_;
  double fps_;
  bool skip_bad_frames_;
  bool colour_;                // SourceOptions::colour
  bool decoded_gray_ = false;  // an image was decoded straight to gray (!colour_)
  std::vector<uchar> bytes_;   // encoded file, capacity kept between images
  cv::Mat scratch_;            // what imdecode made of the latest file
  cv::Mat decoded_;            // the latest good image; same buffer while the size stays
  FramePlanes planes_;
  cv::Size first_size_;
  bool primed_size_ = false;  // first_size_ is known
  size_t position_ = 0;
  uint64_t skipped_ = 0;
  bool primed_ = false;  // decoded_ holds image position_, decoded by prime()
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

  auto source = std::make_unique<ImageFolderSource>(folder, std::move(images), *options.fps,
                                                    options.skip_bad_frames, options.colour);
  source->prime();
  return source;
}

}  // namespace monocle::detail
