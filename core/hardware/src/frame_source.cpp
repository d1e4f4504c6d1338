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

// Orientation for each frame: the IMU track, else the fixed pitch, else none.
class OrientationSource {
 public:
  explicit OrientationSource(const SourceOptions& options) {
    if (options.imu) {
      track_.emplace(OrientationTrack::load(*options.imu));
      if (options.fixed_pitch_deg) {
        spdlog::warn("both an IMU file and a fixed pitch were given; using the IMU file {}",
                     options.imu->string());
      }
    } else if (options.fixed_pitch_deg) {
      fixed_ = Orientation{*options.fixed_pitch_deg, 0.0F};
    }
  }

  [[nodiscard]] std::optional<Orientation> at(double t) const {
    if (track_) return track_->at(t);
    return fixed_;
  }

 private:
  std::optional<OrientationTrack> track_;
  std::optional<Orientation> fixed_;
};

// Forward speed for each frame: the odometry track, else the fixed speed, else none.
class SpeedSource {
 public:
  explicit SpeedSource(const SourceOptions& options) {
    if (options.odometry) {
      if (options.fixed_speed_mps) {
        throw InputError({Diagnostic{
            *options.odometry, {}, "--odometry and --speed both give the speed; pass only one"}});
      }
      track_.emplace(SpeedTrack::load(*options.odometry));
    } else if (options.fixed_speed_mps) {
      fixed_ = *options.fixed_speed_mps;
    }
  }

  [[nodiscard]] std::optional<double> at(double t) const {
    if (track_) return track_->at(t);
    return fixed_;
  }

 private:
  std::optional<SpeedTrack> track_;
  std::optional<double> fixed_;
};

// Holds frames from recorded sources back until their timestamp, measured
// from when the first frame came out, so a file plays like a camera.
class RealtimePacer {
 public:
  void wait_for(double timestamp_s) {
    const auto now = std::chrono::steady_clock::now();
    if (!start_) {
      start_ = now - std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(timestamp_s));
      return;
    }
    const auto due = *start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(timestamp_s));
    if (due > now) std::this_thread::sleep_until(due);
  }

 private:
  std::optional<std::chrono::steady_clock::time_point> start_;
};

class ConfiguredSource final : public FrameSource {
 public:
  ConfiguredSource(std::unique_ptr<FrameSource> inner, OrientationSource orientation,
                   SpeedSource speed, const SourceOptions& options)
      : inner_(std::move(inner)),
        orientation_(std::move(orientation)),
        speed_(std::move(speed)),
        pace_(options.realtime && inner_->kind() != SourceKind::camera &&
              inner_->kind() != SourceKind::pipeline_or_url) {}

  bool next(CapturedFrame& frame) override {
    if (!inner_->next(frame)) return false;
    frame.orientation = orientation_.at(frame.timestamp_s);
    frame.speed_mps = speed_.at(frame.timestamp_s);
    if (pace_) pacer_.wait_for(frame.timestamp_s);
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
  void detach_buffers() override { inner_->detach_buffers(); }

 private:
  std::unique_ptr<FrameSource> inner_;
  OrientationSource orientation_;
  SpeedSource speed_;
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
