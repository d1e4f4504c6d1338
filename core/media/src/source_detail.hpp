// Pieces shared by the frame sources of the media module
// (core/media/src/frame_source_*.cpp); the sources themselves are declared
// by the hardware role (frame_source_detail.hpp), which opens them.
#ifndef MONOCLE_MEDIA_SRC_SOURCE_DETAIL_HPP
#define MONOCLE_MEDIA_SRC_SOURCE_DETAIL_HPP

#include "frame_source_detail.hpp"
#include "monocle/hardware/frame_source.hpp"

#include <opencv2/videoio.hpp>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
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
  // Lets go of the planes handed out: the next assign() converts into new
  // buffers (FrameSource::detach_buffers).
  void detach() noexcept {
    without_alpha_.release();
    eight_bit_.release();
    gray_.release();
  }

 private:
  cv::Mat without_alpha_;  // BGR from BGRA
  cv::Mat eight_bit_;      // 8-bit from 16-bit or floating point
  cv::Mat gray_;           // GRAY8 when the image is colour
};

// What the live sources (cameras, streams, pipelines) share: frames numbered
// and timed by the steady clock from the first one, and how a stream ends.
class LiveStream {
 public:
  explicit LiveStream(std::string label) : label_(std::move(label)) {}

  // Numbers `frame` and stamps it with the clock's time since the first frame.
  void stamp(CapturedFrame& frame);
  // The same for a frame that arrived at `arrived` as the source's frame
  // `sequence` (counting the ones dropped before it).
  void stamp(CapturedFrame& frame, std::chrono::steady_clock::time_point arrived,
             uint64_t sequence);
  // Ends the stream as failed: logs the reason (after the label); false.
  bool fail(const std::string& why);
  // Ends the stream cleanly (info log); false.
  bool end();

  [[nodiscard]] const std::string& label() const noexcept { return label_; }
  [[nodiscard]] uint64_t delivered() const noexcept { return delivered_; }
  [[nodiscard]] bool ended() const noexcept { return ended_; }
  [[nodiscard]] const std::optional<std::string>& failure() const noexcept { return failure_; }

 private:
  std::string label_;
  std::chrono::steady_clock::time_point first_frame_time_;
  uint64_t delivered_ = 0;
  bool ended_ = false;
  std::optional<std::string> failure_;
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

// A GStreamer pipeline ending in appsink (frame_source_pipeline.cpp).
// `latest_wins`: drop buffers the run has not taken in time (live
// pipelines always do; --realtime asks for it on the others).
std::unique_ptr<FrameSource> open_pipeline_source(const std::string& description,
                                                  const std::atomic<bool>* stop, bool latest_wins);

}  // namespace monocle::detail

#endif
