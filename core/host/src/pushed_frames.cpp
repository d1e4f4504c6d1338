#include "pushed_frames.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>

namespace monocle::host {
namespace {

int channels_of(PixelFormat format) noexcept {
  return format == PixelFormat::gray8 ? 1 : 3;
}

// Refuses what the agents could not read or would misread, with the field
// named, before anything of the frame is used.
void check_frame(const Frame& frame, const std::optional<double>& last_timestamp_s) {
  const auto refuse = [](const std::string& what) { throw Error("push: " + what); };
  if (frame.width <= 0 || frame.height <= 0) {
    refuse("width and height must be 1 or more (got " + std::to_string(frame.width) + " x " +
           std::to_string(frame.height) + ")");
  }
  if (frame.data == nullptr) refuse("data is null");
  const std::size_t row =
      static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(channels_of(frame.format));
  if (frame.stride < row) {
    refuse("stride " + std::to_string(frame.stride) + " is shorter than a row (" +
           std::to_string(row) + " bytes)");
  }
  if (!std::isfinite(frame.timestamp_s)) refuse("timestamp_s must be finite");
  if (last_timestamp_s.has_value() && frame.timestamp_s < *last_timestamp_s) {
    refuse("timestamp_s " + std::to_string(frame.timestamp_s) + " is before the last frame's (" +
           std::to_string(*last_timestamp_s) + ")");
  }
  // NaN fails both comparisons, so it is refused too (as --pitch is).
  if (frame.pitch_deg.has_value() && !(*frame.pitch_deg >= -90.0 && *frame.pitch_deg <= 90.0)) {
    refuse("pitch_deg must be within -90..90");
  }
  if (!std::isfinite(frame.roll_deg)) refuse("roll_deg must be finite");
  if (frame.speed_mps.has_value() && !(*frame.speed_mps >= -100.0 && *frame.speed_mps <= 100.0)) {
    refuse("speed_mps must be within -100..100");
  }
}

}  // namespace

PushedFrames::PushedFrames(const PushOptions& options) : options_(options) {
  if (!(options.fps >= 0.0 && options.fps <= 1000.0)) {
    throw Error("open_push: fps must be within [0, 1000] (0: unknown)");
  }
}

void PushedFrames::offer(const Frame& frame) {
  check_frame(frame, last_timestamp_s_);
  offered_ = &frame;
}

bool PushedFrames::next(CapturedFrame& captured) {
  if (offered_ == nullptr) return false;
  const Frame& frame = *offered_;
  offered_ = nullptr;
  last_timestamp_s_ = frame.timestamp_s;
  const int type = frame.format == PixelFormat::gray8 ? CV_8UC1 : CV_8UC3;
  // The program's pixels, borrowed for the copy only (cv::Mat wants a
  // non-const pointer, and is only read here).
  const cv::Mat borrowed(frame.height, frame.width, type,
                         const_cast<std::uint8_t*>(frame.data),  // NOLINT: read only
                         frame.stride);
  if (frame.format == PixelFormat::rgb8) {
    cv::cvtColor(borrowed, captured.image, cv::COLOR_RGB2BGR);
  } else {
    borrowed.copyTo(captured.image);
  }
  if (frame.format == PixelFormat::gray8) {
    captured.gray = captured.image;
  } else {
    cv::cvtColor(captured.image, captured.gray, cv::COLOR_BGR2GRAY);
  }
  captured.sequence = sequence_++;
  captured.timestamp_s = frame.timestamp_s;
  captured.orientation.reset();
  if (frame.pitch_deg.has_value()) {
    captured.orientation =
        Orientation{static_cast<float>(*frame.pitch_deg), static_cast<float>(frame.roll_deg)};
  }
  captured.speed_mps = frame.speed_mps;
  return true;
}

SourceKind PushedFrames::kind() const noexcept {
  // The session schedules a camera's frames in real time: what `realtime` asks.
  return options_.realtime ? SourceKind::camera : SourceKind::video_file;
}

std::string PushedFrames::describe() const {
  return "the program (pushed frames)";
}

double PushedFrames::nominal_fps() const noexcept {
  return options_.fps;
}

}  // namespace monocle::host
