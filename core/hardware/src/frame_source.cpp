// open_frame_source: picks the source for a --source string and wraps it
// with what every source shares, orientation and real-time pacing.
#include "frame_source_detail.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/hardware/orientation_track.hpp"
#include "monocle/hardware/speed_track.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <thread>

namespace monocle {
namespace {

bool is_url(std::string_view source) {
  const size_t separator = source.find("://");
  if (separator == std::string_view::npos || separator == 0) return false;
  const std::string_view scheme = source.substr(0, separator);
  return std::all_of(scheme.begin(), scheme.end(), [](unsigned char c) {
    return std::isalnum(c) != 0 || c == '+' || c == '-' || c == '.';
  });
}

SteadyClock::duration input_timeout(const SourceOptions& options) {
  return std::chrono::duration_cast<SteadyClock::duration>(
      std::chrono::duration<double>(options.input_timeout_s));
}

// Orientation for each frame: the live IMU, else the IMU track, else the
// fixed pitch, else none.
class OrientationSource {
 public:
  explicit OrientationSource(const SourceOptions& options) {
    if (options.imu_feed) {
      live_.emplace(options.imu_feed, "the camera orientation", input_timeout(options));
    } else if (options.imu) {
      track_.emplace(OrientationTrack::load(*options.imu));
      if (options.fixed_pitch_deg) {
        spdlog::warn("both an IMU file and a fixed pitch were given; using the IMU file {}",
                     options.imu->string());
      }
    } else if (options.fixed_pitch_deg) {
      fixed_ = Orientation{*options.fixed_pitch_deg, 0.0F};
    }
  }

  [[nodiscard]] std::optional<Orientation> at(double t, InputAge& age) {
    if (live_) return live_->read(SteadyClock::now(), age);
    if (track_) return track_->at(t);
    return fixed_;
  }

 private:
  std::optional<LiveInput<Orientation>> live_;
  std::optional<OrientationTrack> track_;
  std::optional<Orientation> fixed_;
};

// Forward speed for each frame: the live odometry, else the odometry track,
// else the fixed speed, else none.
class SpeedSource {
 public:
  explicit SpeedSource(const SourceOptions& options) {
    if (options.odometry_feed) {
      live_.emplace(options.odometry_feed, "the speed", input_timeout(options));
    } else if (options.odometry) {
      if (options.fixed_speed_mps) {
        throw InputError({Diagnostic{
            *options.odometry, {}, "--odometry and --speed both give the speed; pass only one"}});
      }
      track_.emplace(SpeedTrack::load(*options.odometry));
    } else if (options.fixed_speed_mps) {
      fixed_ = *options.fixed_speed_mps;
    }
  }

  [[nodiscard]] std::optional<double> at(double t, InputAge& age) {
    if (live_) return live_->read(SteadyClock::now(), age);
    if (track_) return track_->at(t);
    return fixed_;
  }

 private:
  std::optional<LiveInput<double>> live_;
  std::optional<SpeedTrack> track_;
  std::optional<double> fixed_;
};

// Plays a recorded source like a camera: each frame is held back until its
// timestamp, measured from when the first frame came out, and a frame whose
// successor is already due when it would be read is passed over (latest
// frame wins), so a run slower than the file falls behind by at most one
// frame instead of queueing. When reading the file is itself slower than
// its rate, passing over frames cannot catch up: the pacer then takes the
// next frame and moves its clock on to it, so the run decides on what it
// can read instead of skipping to the end.
class RealtimePacer {
 public:
  using Clock = std::chrono::steady_clock;

  // Passes over the frames of `source` that are already stale (the one after
  // them is due): `last_timestamp_s` is the last frame's, `fps` the nominal
  // rate (0: unknown, then nothing is passed over). False at the end of the input.
  bool skip_stale(FrameSource& source, double fps) {
    if (!start_ || !(fps > 0.0)) return true;
    const double period_s = 1.0 / fps;
    // Frame n+1 (at last + period) is stale when frame n+2 is due already.
    while (due(last_timestamp_s_ + 2.0 * period_s) <= Clock::now()) {
      const Clock::time_point before = Clock::now();
      const std::optional<double> skipped = source.skip_next();
      if (!skipped) return false;
      last_timestamp_s_ = *skipped;
      ++dropped_;
      // Grabbing one frame took a period or more: every skip loses as much
      // time as it wins, so skipping on would pass over the rest of the file.
      if (Clock::now() - before >= seconds(period_s)) {
        fall_behind(source, fps);
        break;
      }
    }
    return true;
  }

  // Waits until `timestamp_s` is due; returns when it was due (the frame's
  // capture time).
  Clock::time_point wait_for(double timestamp_s) {
    last_timestamp_s_ = timestamp_s;
    if (!start_) {
      const Clock::time_point now = Clock::now();
      start_ = now - seconds(timestamp_s);
      return now;
    }
    const Clock::time_point when = due(timestamp_s);
    if (when > Clock::now()) std::this_thread::sleep_until(when);
    return when;
  }

  [[nodiscard]] uint64_t dropped() const noexcept { return dropped_; }

 private:
  // The file cannot be read at its rate: its next frame is due now, so a
  // frame waits for no backlog of earlier ones (bounded latency), and the
  // run says so once.
  void fall_behind(const FrameSource& source, double fps) {
    const Clock::time_point next_due = due(last_timestamp_s_ + (1.0 / fps));
    const Clock::time_point now = Clock::now();
    if (next_due < now) *start_ += now - next_due;
    if (!warned_) {
      warned_ = true;
      spdlog::warn(
          "--realtime: passing over a frame of {} took longer than a frame period at {:g} "
          "frames a second, so skipping could not catch up: the next frame was taken and the "
          "clock moved on to it. When reading the file is slower than its frame rate this "
          "repeats (said once): it plays as fast as it can be read, about every other frame "
          "decided",
          source.describe(), fps);
    }
  }

  static Clock::duration seconds(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }
  [[nodiscard]] Clock::time_point due(double timestamp_s) const {
    return *start_ + seconds(timestamp_s);
  }

  std::optional<Clock::time_point> start_;
  double last_timestamp_s_ = 0.0;
  uint64_t dropped_ = 0;
  bool warned_ = false;
};

class ConfiguredSource final : public FrameSource {
 public:
  ConfiguredSource(std::unique_ptr<FrameSource> inner, OrientationSource orientation,
                   SpeedSource speed, const SourceOptions& options)
      : inner_(std::move(inner)),
        orientation_(std::move(orientation)),
        speed_(std::move(speed)),
        live_(inner_->kind() == SourceKind::camera ||
              inner_->kind() == SourceKind::pipeline_or_url),
        pace_(options.realtime && !live_) {}

  bool next(CapturedFrame& frame) override {
    if (pace_ && !pacer_.skip_stale(*inner_, inner_->nominal_fps())) return false;
    if (!inner_->next(frame)) return false;
    // Live sources stamp the time they got the frame themselves.
    if (pace_) {
      frame.captured_at = pacer_.wait_for(frame.timestamp_s);
    } else if (!live_) {
      frame.captured_at = std::chrono::steady_clock::now();
    }
    // After the pacing wait: a live input's value is read as the frame goes out.
    frame.orientation = orientation_.at(frame.timestamp_s, frame.imu_input);
    frame.speed_mps = speed_.at(frame.timestamp_s, frame.odometry_input);
    return true;
  }

  [[nodiscard]] SourceKind kind() const noexcept override { return inner_->kind(); }
  [[nodiscard]] std::string describe() const override { return inner_->describe(); }
  [[nodiscard]] double nominal_fps() const noexcept override { return inner_->nominal_fps(); }
  [[nodiscard]] std::optional<uint64_t> expected_frames() const override {
    return inner_->expected_frames();
  }
  [[nodiscard]] std::optional<std::string> failure() const override { return inner_->failure(); }
  [[nodiscard]] uint64_t skipped_frames() const override { return inner_->skipped_frames(); }
  [[nodiscard]] uint64_t dropped_frames() const override {
    return inner_->dropped_frames() + pacer_.dropped();
  }
  void detach_buffers() override { inner_->detach_buffers(); }

 private:
  std::unique_ptr<FrameSource> inner_;
  OrientationSource orientation_;
  SpeedSource speed_;
  bool live_;
  bool pace_;
  RealtimePacer pacer_;
};

void check_fps(const SourceOptions& options) {
  if (options.fps && !(*options.fps > 0.0 && std::isfinite(*options.fps))) {
    throw InputError({Diagnostic{options.source,
                                 {},
                                 "--fps must be a positive number of frames per second, got " +
                                     std::to_string(*options.fps)}});
  }
}

}  // namespace

SourceKind classify_source(std::string_view source) {
  const bool digits_only =
      !source.empty() && std::all_of(source.begin(), source.end(),
                                     [](unsigned char c) { return std::isdigit(c) != 0; });
  if (digits_only || source.starts_with("/dev/video")) return SourceKind::camera;
  if (source.find('!') != std::string_view::npos || is_url(source)) {
    return SourceKind::pipeline_or_url;
  }
  std::error_code ec;
  if (std::filesystem::is_directory(std::filesystem::path(source), ec)) {
    return SourceKind::image_folder;
  }
  return SourceKind::video_file;
}

std::unique_ptr<FrameSource> open_frame_source(const SourceOptions& options) {
  if (options.source.empty()) {
    throw InputError({Diagnostic{"--source",
                                 {},
                                 "no source given; pass a video file, a folder of images, a "
                                 "camera index or /dev/videoN, a GStreamer pipeline or a URL"}});
  }
  check_fps(options);
  // The sidecars are checked before the video is opened: a malformed one is
  // reported even when the video is fine, and before a camera starts.
  OrientationSource orientation(options);
  SpeedSource speed(options);

  std::unique_ptr<FrameSource> source;
  switch (classify_source(options.source)) {
    case SourceKind::video_file:
      source = detail::open_video_file(options.source, options);
      break;
    case SourceKind::image_folder:
      source = detail::open_image_folder(options.source, options);
      break;
    case SourceKind::camera:
    case SourceKind::pipeline_or_url:
      source = detail::open_live_source(options.source, options);
      break;
  }
  spdlog::info("source: {}", source->describe());
  return std::make_unique<ConfiguredSource>(std::move(source), std::move(orientation),
                                            std::move(speed), options);
}

}  // namespace monocle
