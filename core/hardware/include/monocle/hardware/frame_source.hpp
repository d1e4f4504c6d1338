// The hardware agent: delivers frames from a video file, a folder of images,
// a camera, a GStreamer pipeline or a network stream, with timestamps and
// camera orientation, into buffers that are reused from frame to frame.
#ifndef MONOCLE_HARDWARE_FRAME_SOURCE_HPP
#define MONOCLE_HARDWARE_FRAME_SOURCE_HPP

#include "monocle/base/input_age.hpp"
#include "monocle/hardware/live_value.hpp"

#include <opencv2/core.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace monocle {

struct Orientation {
  float pitch_deg = 0.0F;  // 0 = level, -90 = straight down
  float roll_deg = 0.0F;
};

// Live inputs (the run room starts them from --imu / --odometry addresses).
using OrientationFeed = LiveFeed<Orientation>;
using SpeedFeed = LiveFeed<double>;  // forward speed, m/s

// One captured frame. The images are owned by the source and overwritten by
// the next call to FrameSource::next(); copy what must outlive it.
struct CapturedFrame {
  uint64_t sequence = 0;   // 0-based
  double timestamp_s = 0;  // from the container for files, the clock for live sources
  cv::Mat image;           // BGR8 or GRAY8 as decoded
  cv::Mat gray;            // GRAY8, same size: `image` itself when that is GRAY8
  std::optional<Orientation> orientation;
  std::optional<double> speed_mps;  // forward speed, from --odometry or --speed
  // With a live --imu / --odometry: how old the value taken was; with none
  // fresh enough, orientation / speed_mps are absent as without the input.
  InputAge imu_input;
  InputAge odometry_input;
  // When the frame was captured, for capture-to-decision latency: when a live
  // source got it (a pipeline: when it reached appsink), when a --realtime
  // file's frame was due, when a file's frame was decoded otherwise.
  std::chrono::steady_clock::time_point captured_at;
};

enum class SourceKind { video_file, image_folder, camera, pipeline_or_url };

struct SourceOptions {
  std::string source;                             // path, folder, index, /dev/videoN, pipeline, URL
  std::optional<double> fps;                      // required for image folders; overrides files
  std::optional<std::filesystem::path> imu;       // sidecar CSV t,pitch_deg,roll_deg
  std::optional<float> fixed_pitch_deg;           // --pitch
  std::optional<std::filesystem::path> odometry;  // sidecar CSV t,speed_mps
  std::optional<double> fixed_speed_mps;          // --speed
  // Live inputs instead of the CSV files (an MQTT topic, a UDP port; the run
  // room starts them): each frame takes the latest value, unknown when it
  // is older than input_timeout_s (--input-timeout).
  std::shared_ptr<const OrientationFeed> imu_feed;
  std::shared_ptr<const SpeedFeed> odometry_feed;
  double input_timeout_s = 0.5;
  bool realtime = false;  // pace files at their frame rate
  // An image of a folder that does not decode is skipped (counted, warned
  // about) instead of ending the run (--skip-bad-frames).
  bool skip_bad_frames = false;
  // The run needs the frames in colour: an agent reads colour, or an output
  // draws the frames (the overlay video, the live view). Without that, a
  // source whose decoder makes gray for less than colour plus a conversion
  // (a folder's JPEG images) decodes straight to GRAY8, and `image` is the
  // gray plane; the others decode as they do in colour (docs/sources.md).
  bool colour = true;
  // Set when the run is to end (a signal): a source that waits for its next
  // frame (a GStreamer pipeline with nothing to give) looks at it every
  // 200 ms and then ends its stream. nullptr: nothing asks.
  const std::atomic<bool>* stop = nullptr;
};

class FrameSource {
 public:
  FrameSource() = default;
  FrameSource(const FrameSource&) = delete;
  FrameSource& operator=(const FrameSource&) = delete;
  FrameSource(FrameSource&&) = delete;
  FrameSource& operator=(FrameSource&&) = delete;
  virtual ~FrameSource() = default;

  // Fills `frame` with the next frame; false at the end of the input or when a
  // live source disappears (the reason is logged). Never throws for end of input.
  virtual bool next(CapturedFrame& frame) = 0;
  [[nodiscard]] virtual SourceKind kind() const noexcept = 0;
  [[nodiscard]] virtual std::string describe() const = 0;         // for logs and summaries
  [[nodiscard]] virtual double nominal_fps() const noexcept = 0;  // 0 if unknown
  // Frames the source will deliver, when it can tell: a folder's images, a
  // video file's frame count (the container's figure, an estimate for some
  // formats). None for live sources. For progress, never for control.
  [[nodiscard]] virtual std::optional<uint64_t> expected_frames() const { return std::nullopt; }

  // Why the stream stopped early, once next() has returned false: empty at a
  // clean end of input, otherwise the logged reason (a camera that vanished, a
  // file cut short, an image that does not decode). Lets the caller tell a run
  // that saw all of its input from one that did not, without exceptions.
  [[nodiscard]] virtual std::optional<std::string> failure() const { return std::nullopt; }

  // Frames of the input left out because they did not decode (only with
  // skip_bad_frames); their sequence numbers are missing from the stream.
  [[nodiscard]] virtual uint64_t skipped_frames() const { return 0; }

  // Frames the source let go of because the run fell behind (latest frame
  // wins): a live pipeline's buffers overwritten before they were taken, a
  // --realtime file's frames whose time had passed. Their sequence numbers
  // are missing from the stream.
  [[nodiscard]] virtual uint64_t dropped_frames() const { return 0; }

  // Passes over the next frame without handing it out (a --realtime file
  // that fell behind), cheaper than next() where the decoder allows (a
  // video file grabs without converting). Returns the frame's timestamp, or
  // none at the end of the input (as next() would return false). The
  // default decodes it into a scratch frame: the buffers of the frame handed
  // out last are overwritten, as by next().
  virtual std::optional<double> skip_next() {
    CapturedFrame scratch;
    if (!next(scratch)) return std::nullopt;
    return scratch.timestamp_s;
  }

  // The frames handed out so far keep their pixels: the next frame is
  // decoded into new buffers instead of over the last one. The session asks
  // for this after the hang guard abandoned a call that may still read the
  // last frame (schedule/hang_guard.hpp); otherwise a source reuses its
  // buffers frame after frame.
  virtual void detach_buffers() = 0;
};

// How open_frame_source reads a --source string. Decided from the text first
// so the rule is predictable: digits only or /dev/videoN -> camera; contains
// '!' -> GStreamer pipeline; scheme:// -> network stream (both
// pipeline_or_url); anything else is a path: an existing directory is an
// image folder, everything else a video file. A file named "0" needs "./0".
[[nodiscard]] SourceKind classify_source(std::string_view source);

// Opens the source the options name. Throws InputError (file, reason, what to
// do) when it cannot be opened, or when the IMU file is malformed.
std::unique_ptr<FrameSource> open_frame_source(const SourceOptions& options);

}  // namespace monocle

#endif
