// Pieces shared by the frame sources in core/src/frame_source_*.cpp; not part
// of the public interface (open_frame_source is).
#ifndef MONOCLE_HARDWARE_SRC_FRAME_SOURCE_DETAIL_HPP
#define MONOCLE_HARDWARE_SRC_FRAME_SOURCE_DETAIL_HPP

#include "monocle/hardware/frame_source.hpp"

#include <opencv2/videoio.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace monocle::detail {

// Turns whatever a decoder produced (BGR, GRAY, BGRA, 16-bit, float) into the
// BGR8/GRAY8 image and GRAY8 plane a CapturedFrame carries, writing into
// members so frames of one size reuse the same pixel buffers.
class FramePlanes {
 public:
  // Points frame.image and frame.gray at the converted planes. Returns false
  // (and sets `why`) for pixel formats there is no sensible 8-bit view of.
  bool assign(const cv::Mat& decoded, CapturedFrame& frame, std::string& why);

 private:
  cv::Mat without_alpha_;  // BGR from BGRA
  cv::Mat eight_bit_;      // 8-bit from 16-bit or floating point
  cv::Mat gray_;           // GRAY8 when the image is colour
};

// "640x480", "30 fps" style fragments for describe().
std::string size_text(const cv::Mat& image);
std::string fps_text(double fps);

// Name order in which "2.png" comes before "10.png": digit runs compare by
// value, everything else byte by byte; a total order (ties broken by the
// plain string) so sorting is deterministic.
bool natural_less(std::string_view a, std::string_view b);

// Image files (by extension, case-insensitive; hidden files skipped) directly
// inside `folder`, in natural name order.
std::vector<std::filesystem::path> list_images(const std::filesystem::path& folder);

// The concrete sources. Each throws InputError when it cannot start.
std::unique_ptr<FrameSource> open_video_file(const std::filesystem::path& file,
                                             const SourceOptions& options);
std::unique_ptr<FrameSource> open_image_folder(const std::filesystem::path& folder,
                                               const SourceOptions& options);
std::unique_ptr<FrameSource> open_live_source(const std::string& source,
                                              const SourceOptions& options);

}  // namespace monocle::detail

#endif
