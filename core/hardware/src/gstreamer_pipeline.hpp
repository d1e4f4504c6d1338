// A GStreamer pipeline ending in appsink, run by monocle itself instead of
// OpenCV's backend: OpenCV 4.6 never reads the pipeline's bus after it has
// started, so an element that fails mid-stream (its error is followed by an
// end of stream) looks like a clean end. Here the bus is read, and the
// element's own message becomes the failure.
#ifndef MONOCLE_HARDWARE_SRC_GSTREAMER_PIPELINE_HPP
#define MONOCLE_HARDWARE_SRC_GSTREAMER_PIPELINE_HPP

#include <opencv2/core.hpp>

#include <atomic>
#include <memory>
#include <optional>
#include <string>

namespace monocle::detail {

class GstreamerPipeline {
 public:
  // Parses and starts `description`. Throws InputError naming the pipeline
  // and GStreamer's reason when it does not parse, has no appsink or will
  // not start.
  // `stop`, when set, ends a wait for the next buffer (pull() answers
  // end_of_stream); nullptr: pull() waits for a buffer, an error or the end.
  GstreamerPipeline(const std::string& description, const std::atomic<bool>* stop);
  GstreamerPipeline(const GstreamerPipeline&) = delete;
  GstreamerPipeline& operator=(const GstreamerPipeline&) = delete;
  GstreamerPipeline(GstreamerPipeline&&) = delete;
  GstreamerPipeline& operator=(GstreamerPipeline&&) = delete;
  ~GstreamerPipeline();

  enum class Pulled { frame, end_of_stream, error };
  // The next buffer, copied into `image` (BGR8 or GRAY8; the same pixel
  // buffer while the size stays). On `error`, `why` is the failing
  // element's name, message and debug detail.
  Pulled pull(cv::Mat& image, std::string& why);

  // The frame rate the caps announce; 0 before the first buffer or when the
  // caps give none (live sources often say 0/1).
  [[nodiscard]] double fps() const noexcept { return fps_; }

 private:
  struct Handles;  // GStreamer objects, kept out of this header
  std::unique_ptr<Handles> handles_;
  std::optional<std::string> error_;  // seen on the bus, reported at the next pull
  const std::atomic<bool>* stop_;
  double fps_ = 0.0;
};

}  // namespace monocle::detail

#endif
