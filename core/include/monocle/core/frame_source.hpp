// The hardware agent: delivers frames from a video file, a folder of images,
// a camera, a GStreamer pipeline or a network stream, with timestamps and
// camera orientation, into buffers that are reused from frame to frame.
#ifndef MONOCLE_CORE_FRAME_SOURCE_HPP
#define MONOCLE_CORE_FRAME_SOURCE_HPP

#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace monocle {

struct Orientation {
  float pitch_deg = 0.0F;  // 0 = level, -90 = straight down
  float roll_deg = 0.0F;
};

// One captured frame. The images are owned by the source and overwritten by
// the next call to FrameSource::next(); copy what must outlive it.
struct CapturedFrame {
  uint64_t sequence = 0;   // 0-based
  double timestamp_s = 0;  // from the container for files, the clock for live sources
  cv::Mat image;           // BGR8 or GRAY8 as decoded
  cv::Mat gray;            // GRAY8, same size
  std::optional<Orientation> orientation;
};

enum class SourceKind { video_file, image_folder, camera, pipeline_or_url };

struct SourceOptions {
  std::string source;                         // path, folder, index, /dev/videoN, pipeline, URL
  std::optional<double> fps;                  // required for image folders; overrides files
  std::optional<std::filesystem::path> imu;   // sidecar CSV t,pitch_deg,roll_deg
  std::optional<float> fixed_pitch_deg;       // --pitch
  bool realtime = false;                      // pace files at their frame rate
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
  [[nodiscard]] virtual std::string describe() const = 0;  // for logs and summaries
  [[nodiscard]] virtual double nominal_fps() const noexcept = 0;  // 0 if unknown
};

// Opens the source the options name. Throws InputError (file, reason, what to
// do) when it cannot be opened, or when the IMU file is malformed.
std::unique_ptr<FrameSource> open_frame_source(const SourceOptions& options);

}  // namespace monocle

#endif
