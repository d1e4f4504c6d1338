// A GStreamer pipeline ending in appsink, run by monocle itself instead of
// OpenCV's backend: OpenCV 4.6 never reads the pipeline's bus after it has
// started, so an element that fails mid-stream (its error is followed by an
// end of stream) looks like a clean end. Here the bus is read, and the
// element's own message becomes the failure.
#ifndef MONOCLE_HARDWARE_SRC_GSTREAMER_PIPELINE_HPP
#define MONOCLE_HARDWARE_SRC_GSTREAMER_PIPELINE_HPP

#include <opencv2/core.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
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
  // `latest_wins`: appsink drops a buffer the run has not taken when the
  // next one comes (drop=true) instead of holding the pipeline back; a live
  // pipeline (a camera, videotestsrc is-live=true) always does, since it
  // cannot be held back without its frames going stale.
  GstreamerPipeline(const std::string& description, const std::atomic<bool>* stop,
                    bool latest_wins);
  GstreamerPipeline(const GstreamerPipeline&) = delete;
  GstreamerPipeline& operator=(const GstreamerPipeline&) = delete;
  GstreamerPipeline(GstreamerPipeline&&) = delete;
  GstreamerPipeline& operator=(GstreamerPipeline&&) = delete;
  ~GstreamerPipeline();

  enum class Pulled { frame, end_of_stream, error };
  // When a pulled buffer reached appsink, and its number among all the
  // buffers that did (dropped ones included), from 0.
  struct Arrival {
    std::chrono::steady_clock::time_point at;
    uint64_t sequence = 0;
  };
  // The next buffer, copied into `image` (BGR8 or GRAY8; the same pixel
  // buffer while the size stays), and when it arrived. On `error`, `why` is
  // the failing element's name, message and debug detail.
  Pulled pull(cv::Mat& image, std::string& why, Arrival& arrival);

  // Buffers that reached appsink before the last one pulled and were never
  // pulled: dropped because the run was slower than the pipeline.
  [[nodiscard]] uint64_t dropped() const noexcept;
  // Whether appsink drops (latest_wins, or a live pipeline).
  [[nodiscard]] bool drops() const noexcept { return drops_; }

  // The frame rate the caps announce; 0 before the first buffer or when the
  // caps give none (live sources often say 0/1).
  [[nodiscard]] double fps() const noexcept { return fps_; }

 private:
  struct Handles;  // GStreamer objects, kept out of this header
  std::unique_ptr<Handles> handles_;
  std::optional<std::string> error_;  // seen on the bus, reported at the next pull
  const std::atomic<bool>* stop_;
  double fps_ = 0.0;
  bool drops_ = false;
  uint64_t pulled_ = 0;
  std::optional<uint64_t> last_sequence_;  // of the last buffer pulled
};

}  // namespace monocle::detail

#endif
