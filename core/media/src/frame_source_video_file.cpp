// Frames from a video file, timed by the container (or by --fps).
#include "source_detail.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/hardware/video_end.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <system_error>

namespace monocle::detail {
namespace {

// Containers without usable timing still need a clock; 30 fps is the most
// common rate, and the warning tells the user how to be exact.
constexpr double assumed_fps = 30.0;

[[noreturn]] void fail(const std::filesystem::path& file, std::string message) {
  throw InputError({Diagnostic{file, {}, std::move(message)}});
}

// FFmpeg first: it decodes every container Debian ships codecs for and gives
// container timestamps; any other backend (GStreamer, image sequences) is a
// fallback for what FFmpeg refuses.
bool open_capture(cv::VideoCapture& capture, const std::filesystem::path& file) {
  return capture.open(file.string(), cv::CAP_FFMPEG) || capture.open(file.string(), cv::CAP_ANY);
}

class VideoFileSource final : public FrameSource {
 public:
  VideoFileSource(std::filesystem::path file, const SourceOptions& options)
      : file_(std::move(file)), fps_override_(options.fps) {
    std::error_code ec;
    if (!std::filesystem::exists(file_, ec)) {
      fail(file_, "video file not found; check the path given to --source");
    }
    if (!open_capture(capture_, file_)) {
      fail(file_,
           "cannot be opened as a video: no backend decodes it (FFmpeg); check that the "
           "container and codec are supported, e.g. with `ffprobe " +
               file_.string() + "`");
    }
    backend_ = capture_.getBackendName();
    container_fps_ = capture_.get(cv::CAP_PROP_FPS);
    expected_frames_ = capture_.get(cv::CAP_PROP_FRAME_COUNT);
    // Reading the first frame now turns "opens but holds no picture" (a file
    // cut short, an unsupported codec) into an error the user sees at once.
    if (!capture_.read(decoded_) || decoded_.empty()) {
      fail(file_,
           "opened but no frame could be decoded; the file may be truncated, or its codec "
           "unsupported: check it with `ffprobe " +
               file_.string() + "`");
    }
    primed_ = true;
    if (!fps_override_ && !has_container_fps()) {
      spdlog::warn(
          "{}: the container gives no frame rate; assuming {} fps where timestamps are "
          "missing (pass --fps to set it)",
          file_.string(), assumed_fps);
    }
  }

  bool next(CapturedFrame& frame) override {
    if (ended_) return false;
    try {
      if (!primed_ && !capture_.read(decoded_)) return finish();
      primed_ = false;
      std::string why;
      if (!planes_.assign(decoded_, frame, why)) return fail_stream(why);
    } catch (const cv::Exception& error) {
      return fail_stream(std::string("decoder error: ") + error.what());
    }
    frame.sequence = delivered_;
    note_position();
    frame.timestamp_s = timestamp_of(delivered_);
    ++delivered_;
    return true;
  }

  // A stale frame of a --realtime file is grabbed (demuxed and decoded) but
  // not retrieved: no conversion to BGR, no gray plane.
  std::optional<double> skip_next() override {
    if (ended_) return std::nullopt;
    try {
      if (!primed_ && !capture_.grab()) {
        finish();
        return std::nullopt;
      }
    } catch (const cv::Exception& error) {
      fail_stream(std::string("decoder error: ") + error.what());
      return std::nullopt;
    }
    primed_ = false;
    note_position();
    const double timestamp_s = timestamp_of(delivered_);
    ++delivered_;
    return timestamp_s;
  }

  [[nodiscard]] SourceKind kind() const noexcept override { return SourceKind::video_file; }

  [[nodiscard]] std::string describe() const override {
    return "video file " + file_.string() + " (" + size_text(decoded_) + ", " +
           fps_text(nominal_fps()) + ", " + backend_ + ")";
  }

  [[nodiscard]] double nominal_fps() const noexcept override {
    if (fps_override_) return *fps_override_;
    return has_container_fps() ? container_fps_ : 0.0;
  }

  [[nodiscard]] std::optional<std::string> failure() const override { return failure_; }
  void detach_buffers() override {
    if (!primed_) decoded_.release();  // a primed frame is not handed out yet
    planes_.detach();
  }

  [[nodiscard]] std::optional<uint64_t> expected_frames() const override {
    if (!(expected_frames_ >= 1.0 && std::isfinite(expected_frames_))) return std::nullopt;
    return static_cast<uint64_t>(std::llround(expected_frames_));
  }

 private:
  [[nodiscard]] bool has_container_fps() const noexcept {
    return container_fps_ > 0.0 && std::isfinite(container_fps_);
  }
  [[nodiscard]] double counting_fps() const noexcept {
    if (fps_override_) return *fps_override_;
    return has_container_fps() ? container_fps_ : assumed_fps;
  }

  // Keeps the container's time of the latest frame (whatever --fps says) and
  // whether it has kept increasing, for telling the end of the file from a cut.
  void note_position() {
    const double position_s = capture_.get(cv::CAP_PROP_POS_MSEC) / 1000.0;
    if (delivered_ == 0) first_container_s_ = position_s;
    const double t = position_s - first_container_s_;
    if (!std::isfinite(t) || (delivered_ > 0 && !(t > last_container_s_))) {
      container_times_usable_ = false;
    }
    last_container_s_ = t;
  }

  // Seconds since the first frame: the container's timestamp while it keeps
  // increasing; from the first one that does not (missing, repeated, out of
  // order) onwards, counted frames at the nominal rate, continuing from the
  // last good timestamp so time never jumps back.
  double timestamp_of(uint64_t index) {
    if (fps_override_) return static_cast<double>(index) / *fps_override_;
    if (!counting_frames_) {
      const double position_s = capture_.get(cv::CAP_PROP_POS_MSEC) / 1000.0;
      if (index == 0) first_position_s_ = position_s;
      const double t = position_s - first_position_s_;
      if (index == 0 || (std::isfinite(t) && t > last_timestamp_s_)) {
        last_timestamp_s_ = t;
        return t;
      }
      spdlog::warn(
          "{}: container timestamps stop increasing at frame {}; timing frames at {} "
          "from here (pass --fps to choose the rate)",
          file_.string(), index, fps_text(counting_fps()));
      counting_frames_ = true;
      counting_base_index_ = index - 1;
      counting_base_s_ = last_timestamp_s_;
    }
    last_timestamp_s_ =
        counting_base_s_ + static_cast<double>(index - counting_base_index_) / counting_fps();
    return last_timestamp_s_;
  }

  bool finish() {
    ended_ = true;
    VideoEnd end;
    end.decoded_frames = delivered_;
    end.announced_frames = expected_frames_;
    end.announced_fps = container_fps_;
    if (container_times_usable_ && delivered_ > 0) end.last_frame_s = last_container_s_;
    if (const std::optional<std::string> cut = video_cut_short(end)) {
      return fail_stream(*cut + "; check it with `ffprobe " + file_.string() + "`");
    }
    report_count_mismatch();
    spdlog::info("{}: end of video after {} frames", file_.string(), delivered_);
    return false;
  }

  // A file read to its end with fewer frames than announced: either the
  // count was an estimate (variable frame rate: far off) or FFmpeg dropped a
  // frame it could not decode, which OpenCV does not report (a frame or a
  // few short of an exact count). Only the second is worth a warning.
  void report_count_mismatch() const {
    if (!(expected_frames_ > 0.0 && std::isfinite(expected_frames_))) return;
    const double missing = expected_frames_ - static_cast<double>(delivered_);
    if (missing < 0.5) return;
    const auto announced = static_cast<uint64_t>(std::llround(expected_frames_));
    if (missing <= std::max(2.0, 0.02 * expected_frames_)) {
      spdlog::warn(
          "{}: decoded {} of the {} frames the container announced: a frame may not have "
          "decoded (FFmpeg drops damaged frames without telling), so later frames may be "
          "early against labels; check it with `ffprobe -count_frames {}`",
          file_.string(), delivered_, announced, file_.string());
    } else {
      spdlog::info("{}: decoded {} frames where the container estimated {} (variable frame rate)",
                   file_.string(), delivered_, announced);
    }
  }

  bool fail_stream(const std::string& why) {
    ended_ = true;
    failure_ = file_.string() + ": " + why;
    spdlog::error("{}", *failure_);
    return false;
  }

  std::filesystem::path file_;
  std::optional<double> fps_override_;
  cv::VideoCapture capture_;
  std::string backend_;
  double container_fps_ = 0.0;
  double expected_frames_ = 0.0;
  cv::Mat decoded_;  // the decoder writes into this buffer frame after frame
  FramePlanes planes_;
  bool primed_ = false;  // decoded_ holds a frame read while opening
  bool ended_ = false;
  std::optional<std::string> failure_;
  uint64_t delivered_ = 0;
  double first_position_s_ = 0.0;
  double last_timestamp_s_ = 0.0;
  bool counting_frames_ = false;
  double first_container_s_ = 0.0;
  double last_container_s_ = 0.0;
  bool container_times_usable_ = true;
  uint64_t counting_base_index_ = 0;
  double counting_base_s_ = 0.0;
};

}  // namespace

std::unique_ptr<FrameSource> open_video_file(const std::filesystem::path& file,
                                             const SourceOptions& options) {
  return std::make_unique<VideoFileSource>(file, options);
}

}  // namespace monocle::detail
