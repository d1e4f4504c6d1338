// Frames from a camera or a network stream, timed by the steady clock: live
// sources have no container time worth trusting, and the agents care about
// when a frame arrived. (GStreamer pipelines: frame_source_pipeline.cpp.)
#include "source_detail.hpp"

#include "monocle/base/diagnostics.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

namespace monocle::detail {
namespace {

enum class LiveKind { camera_index, camera_device, pipeline, stream_url };

LiveKind live_kind_of(const std::string& source) {
  if (!source.empty() && std::all_of(source.begin(), source.end(),
                                     [](unsigned char c) { return std::isdigit(c) != 0; })) {
    return LiveKind::camera_index;
  }
  if (source.find('!') != std::string::npos) return LiveKind::pipeline;
  if (source.find("://") != std::string::npos) return LiveKind::stream_url;
  return LiveKind::camera_device;
}

std::string label_of(LiveKind kind, const std::string& source) {
  switch (kind) {
    case LiveKind::camera_index:
    case LiveKind::camera_device:
      return "camera " + source;
    case LiveKind::pipeline:
      return "GStreamer pipeline '" + source + "'";
    case LiveKind::stream_url:
      return "network stream " + source;
  }
  return source;
}

[[noreturn]] void fail(const std::string& source, std::string message) {
  throw InputError({Diagnostic{source, {}, std::move(message)}});
}

void open_or_throw(cv::VideoCapture& capture, LiveKind kind, const std::string& source) {
  switch (kind) {
    case LiveKind::camera_index: {
      int index = 0;
      const auto [end, error] =
          std::from_chars(source.data(), source.data() + source.size(), index);
      if (error != std::errc{} || end != source.data() + source.size()) {
        fail(source, "camera index out of range; cameras are numbered 0, 1, 2, ...");
      }
      if (!capture.open(index, cv::CAP_ANY)) {
        fail(source, "cannot open camera " + source +
                         ": no such camera, or another program is "
                         "using it; list cameras with `ls /dev/video*`");
      }
      return;
    }
    case LiveKind::camera_device: {
      std::error_code ec;
      if (!std::filesystem::exists(source, ec)) {
        fail(source, "camera device not found; list cameras with `ls /dev/video*`");
      }
      if (!capture.open(source, cv::CAP_V4L2)) {
        fail(source,
             "cannot open camera device: it is busy, not a capture device, or not "
             "readable by this user (check the `video` group)");
      }
      return;
    }
    case LiveKind::pipeline:
      // Run by GstreamerPipeline (open_live_source), not through OpenCV:
      // OpenCV's backend hides an element's error behind an end of stream.
      fail(source, "internal: a pipeline reached the OpenCV live source");
    case LiveKind::stream_url:
      if (!capture.open(source, cv::CAP_FFMPEG) && !capture.open(source, cv::CAP_ANY)) {
        fail(source,
             "cannot open network stream: check the address and that the sender is "
             "running, e.g. with `ffprobe " +
                 source + "`");
      }
      return;
  }
}

class LiveSource final : public FrameSource {
 public:
  LiveSource(std::string source, const SourceOptions& options)
      : source_(std::move(source)),
        kind_(live_kind_of(source_)),
        stream_(label_of(kind_, source_)) {
    open_or_throw(capture_, kind_, source_);
    if (options.fps) {
      spdlog::info("{}: --fps is ignored for live sources; frames are timed by the clock",
                   stream_.label());
    }
    if (options.realtime) {
      spdlog::debug("{}: live sources are paced by the sender; --realtime has no effect",
                    stream_.label());
    }
    backend_ = capture_.getBackendName();
  }

  bool next(CapturedFrame& frame) override {
    if (stream_.ended()) return false;
    try {
      if (!capture_.read(decoded_) || decoded_.empty()) return end_of_frames();
      std::string why;
      if (!planes_.assign(decoded_, frame, why)) return stream_.fail(why);
    } catch (const cv::Exception& error) {
      return stream_.fail(std::string("capture error: ") + error.what());
    }
    stream_.stamp(frame);
    return true;
  }

  [[nodiscard]] SourceKind kind() const noexcept override {
    return kind_ == LiveKind::camera_index || kind_ == LiveKind::camera_device
               ? SourceKind::camera
               : SourceKind::pipeline_or_url;
  }

  [[nodiscard]] std::string describe() const override {
    const std::string size = decoded_.empty() ? "size not known yet" : size_text(decoded_);
    return stream_.label() + " (" + size + ", " + fps_text(nominal_fps()) + ", " + backend_ + ")";
  }

  [[nodiscard]] double nominal_fps() const noexcept override {
    try {
      const double fps = capture_.get(cv::CAP_PROP_FPS);
      return fps > 0.0 && std::isfinite(fps) ? fps : 0.0;
    } catch (...) {  // a backend that throws from get() has no rate to tell
      return 0.0;
    }
  }

  [[nodiscard]] std::optional<std::string> failure() const override { return stream_.failure(); }
  void detach_buffers() override {
    decoded_.release();
    planes_.detach();
  }

 private:
  // A camera has no end: when it stops, it vanished (unplugged, driver
  // crash) and that is a failure. Pipelines and streams may end on purpose
  // (num-buffers, a sender that finished), so only "nothing at all" fails.
  bool end_of_frames() {
    const bool is_camera = kind() == SourceKind::camera;
    const uint64_t delivered = stream_.delivered();
    if (is_camera || delivered == 0) {
      return stream_.fail(delivered == 0 ? "delivered no frame"
                                         : "stopped delivering frames after " +
                                               std::to_string(delivered) + " (disconnected?)");
    }
    return stream_.end();
  }

  std::string source_;
  LiveKind kind_;
  cv::VideoCapture capture_;
  std::string backend_;
  cv::Mat decoded_;  // the backend writes into this buffer frame after frame
  FramePlanes planes_;
  LiveStream stream_;
};

}  // namespace

std::unique_ptr<FrameSource> open_live_source(const std::string& source,
                                              const SourceOptions& options) {
  if (live_kind_of(source) == LiveKind::pipeline) {
    if (options.fps) {
      spdlog::info(
          "GStreamer pipeline: --fps is ignored for live sources; frames are timed by "
          "the clock");
    }
    return open_pipeline_source(source, options.stop, options.realtime);
  }
  return std::make_unique<LiveSource>(source, options);
}

}  // namespace monocle::detail
