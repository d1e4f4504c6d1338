#include "monocle/scenegen/sequence.hpp"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace monocle::scene {
namespace {

// Forward difference: the closing speed the camera has from this instant on,
// so a camera that has just stopped is not approaching any more.
constexpr double kStepS = 1e-3;

std::ofstream open_for_writing(const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out)
    throw std::runtime_error(file.string() + ": cannot write; check that the folder is writable");
  return out;
}

}  // namespace

FrameTruth truth_of(const Scenario& scenario, const RenderedView& view, double t) {
  FrameTruth truth;
  const Pose pose = pose_at(scenario.path, t);
  truth.pitch_deg = pose.pitch_deg;
  const int width = view.depth.cols;
  const int height = view.depth.rows;
  const auto roi_w = static_cast<int>(std::lround(width * scenario.rule.central_fraction));
  const auto roi_h = static_cast<int>(std::lround(height * scenario.rule.central_fraction));
  const cv::Rect central((width - roi_w) / 2, (height - roi_h) / 2, roi_w, roi_h);
  int near_pixels = 0;
  double nearest = std::numeric_limits<double>::infinity();
  cv::Vec3f nearest_point;
  for (int y = central.y; y < central.y + central.height; ++y) {
    const auto* depth = view.depth.ptr<float>(y);
    const auto* floor = view.floor.ptr<uint8_t>(y);
    const auto* points = view.points.ptr<cv::Vec3f>(y);
    for (int x = central.x; x < central.x + central.width; ++x) {
      if (floor[x] != 0 || !std::isfinite(depth[x])) continue;
      if (depth[x] < scenario.rule.danger_distance_m) ++near_pixels;
      if (depth[x] < nearest) {
        nearest = depth[x];
        nearest_point = points[x];
      }
    }
  }
  truth.central_share = static_cast<double>(near_pixels) / static_cast<double>(central.area());
  truth.obstacle = truth.central_share >= scenario.rule.min_central_share;
  if (std::isfinite(nearest)) {
    truth.distance_m = nearest;
    const Vec3 point(nearest_point[0], nearest_point[1], nearest_point[2]);
    const Pose later = pose_at(scenario.path, t + kStepS);
    const double depth_now = (point - pose.position).dot(forward_of(pose));
    const double depth_later = (point - later.position).dot(forward_of(later));
    const double closing_speed = (depth_now - depth_later) / kStepS;
    truth.ttc_s =
        closing_speed > 1e-6 ? depth_now / closing_speed : std::numeric_limits<double>::infinity();
  }
  return truth;
}

cv::Mat apply_nuisances(const cv::Mat& clean, const Nuisances& nuisances, double t, uint32_t seed,
                        int frame) {
  cv::Mat image;
  const double gain = 1.0 + nuisances.exposure_amplitude *
                                std::sin(2.0 * std::numbers::pi * t / nuisances.exposure_period_s);
  clean.convertTo(image, CV_32FC3, gain);
  if (nuisances.blur_sigma > 0.0) cv::GaussianBlur(image, image, cv::Size(), nuisances.blur_sigma);
  cv::Mat noise(image.size(), CV_32FC3);
  cv::RNG rng(static_cast<uint64_t>(seed) * 1000003ULL + static_cast<uint64_t>(frame));
  rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0.0), cv::Scalar::all(nuisances.noise_sigma));
  image += noise;
  cv::Mat out;
  image.convertTo(out, CV_8UC3);
  return out;
}

RenderedFrame render_frame(const Scenario& scenario, int frame, uint32_t seed) {
  const double t = frame / scenario.fps;
  const RenderedView view = render(scenario.scene, scenario.camera, pose_at(scenario.path, t));
  return RenderedFrame{apply_nuisances(view.image, scenario.nuisances, t, seed, frame),
                       truth_of(scenario, view, t)};
}

std::string format_label_row(int frame, const FrameTruth& truth) {
  const std::string distance = truth.distance_m ? fmt::format("{:.4f}", *truth.distance_m) : "";
  std::string ttc;
  if (truth.ttc_s) ttc = std::isfinite(*truth.ttc_s) ? fmt::format("{:.4f}", *truth.ttc_s) : "inf";
  return fmt::format("{},{},{},{}", frame, truth.obstacle ? 1 : 0, distance, ttc);
}

void write_scenario(const Scenario& scenario, const std::filesystem::path& out_dir, uint32_t seed) {
  const std::filesystem::path dir = out_dir / scenario.name;
  std::filesystem::create_directories(dir);
  const std::filesystem::path video_file = dir / "video.avi";
  cv::VideoWriter video(video_file.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                        scenario.fps, cv::Size(scenario.camera.width, scenario.camera.height));
  if (!video.isOpened())
    throw std::runtime_error(video_file.string() + ": cannot open an MJPG writer");
  std::ofstream labels = open_for_writing(dir / "labels.csv");
  std::ofstream imu = open_for_writing(dir / "imu.csv");
  labels << "frame,obstacle,distance_m,ttc_s\n";
  imu << "t,pitch_deg,roll_deg\n";
  for (int frame = 0; frame < scenario.frames; ++frame) {
    const RenderedFrame rendered = render_frame(scenario, frame, seed);
    video.write(rendered.image);
    labels << format_label_row(frame, rendered.truth) << '\n';
    imu << fmt::format("{:.4f},{:.2f},0.0\n", frame / scenario.fps, rendered.truth.pitch_deg);
  }
}

void write_manifest(const std::vector<Scenario>& scenarios, const std::filesystem::path& out_dir) {
  std::ofstream out = open_for_writing(out_dir / "manifest.yaml");
  out << "# Written by scenegen: the synthetic suite, paths relative to this file.\nclips:\n";
  for (const Scenario& scenario : scenarios) {
    out << "  # " << scenario.description << "\n";
    out << "  - name: " << scenario.name << "\n";
    out << "    source: " << scenario.name << "/video.avi\n";
    out << "    labels: " << scenario.name << "/labels.csv\n";
    out << "    imu: " << scenario.name << "/imu.csv\n";
  }
}

}  // namespace monocle::scene
