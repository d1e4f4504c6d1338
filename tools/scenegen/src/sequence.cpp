#include "monocle/scenegen/sequence.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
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

// Shortest decimal with at least one digit after the point: 60.0, 1.25, -57.3.
std::string decimal(double value) {
  std::string text = fmt::format("{:.3f}", value);
  while (text.back() == '0' && text[text.size() - 2] != '.') text.pop_back();
  return text;
}

std::string seed_list(const std::vector<uint32_t>& seeds) {
  return fmt::format("{}", fmt::join(seeds, ","));
}

}  // namespace

FrameTruth truth_of(const Scenario& scenario, const RenderedView& view, double t) {
  FrameTruth truth;
  const ObstacleRule& rule = scenario.rule;
  const Pose pose = pose_at(scenario.path, t);
  truth.pitch_deg = pose.pitch_deg;
  const int width = view.depth.cols;
  const int height = view.depth.rows;
  const auto roi_w = static_cast<int>(std::lround(width * rule.central_fraction));
  const auto roi_h = static_cast<int>(std::lround(height * rule.central_fraction));
  const cv::Rect central((width - roi_w) / 2, (height - roi_h) / 2, roi_w, roi_h);
  int near_pixels = 0;
  std::vector<float> depths;
  depths.reserve(static_cast<size_t>(central.area()));
  for (int y = central.y; y < central.y + central.height; ++y) {
    const auto* depth = view.depth.ptr<float>(y);
    const auto* floor = view.floor.ptr<uint8_t>(y);
    for (int x = central.x; x < central.x + central.width; ++x) {
      if (floor[x] != 0 || !std::isfinite(depth[x])) continue;
      if (depth[x] < rule.danger_distance_m) ++near_pixels;
      depths.push_back(depth[x]);
    }
  }
  truth.central_share = static_cast<double>(near_pixels) / static_cast<double>(central.area());
  // The surface distance: the k-th nearest non-floor depth, k the share of
  // the region, so "nearer than D" is "covering the share nearer than D".
  const auto needed = static_cast<size_t>(
      std::max(1.0, std::ceil(rule.min_central_share * static_cast<double>(central.area()))));
  if (depths.size() < needed) return truth;
  std::nth_element(depths.begin(), depths.begin() + static_cast<std::ptrdiff_t>(needed - 1),
                   depths.end());
  const double distance = depths[needed - 1];
  truth.distance_m = distance;
  // The scene is static: every point closes in at the camera's speed along
  // its optical axis (turning on the spot closes in on nothing).
  const Pose later = pose_at(scenario.path, t + kStepS);
  const double closing_speed = (later.position - pose.position).dot(forward_of(pose)) / kStepS;
  truth.ttc_s =
      closing_speed > 1e-6 ? distance / closing_speed : std::numeric_limits<double>::infinity();
  truth.obstacle = distance < rule.danger_distance_m ||
                   (rule.danger_ttc_s.has_value() && *truth.ttc_s < *rule.danger_ttc_s);
  return truth;
}

double exposure_gain(const Nuisances& nuisances, double t) {
  double gain = (1.0 + nuisances.exposure_amplitude *
                           std::sin(2.0 * std::numbers::pi * t / nuisances.exposure_period_s)) *
                (1.0 + nuisances.drift_per_s * t);
  if (nuisances.light_step_s && t >= *nuisances.light_step_s) gain *= nuisances.light_step_gain;
  return std::max(gain, 0.05);
}

cv::Mat apply_nuisances(const cv::Mat& clean, const Nuisances& nuisances, double t, uint32_t seed,
                        int frame) {
  cv::Mat image;
  clean.convertTo(image, CV_32FC3, exposure_gain(nuisances, t));
  if (nuisances.blur_sigma > 0.0) cv::GaussianBlur(image, image, cv::Size(), nuisances.blur_sigma);
  cv::Mat noise(image.size(), CV_32FC3);
  cv::RNG rng(static_cast<uint64_t>(seed) * 1000003ULL + static_cast<uint64_t>(frame));
  rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0.0), cv::Scalar::all(nuisances.noise_sigma));
  image += noise;
  cv::Mat out;
  image.convertTo(out, CV_8UC3);
  return out;
}

RenderedFrame render_frame(const Scenario& scenario, int frame) {
  const double t = frame / scenario.fps;
  const RenderedView view = render(scenario.scene, scenario.camera, pose_at(scenario.path, t));
  cv::Mat image = view.image;
  const Nuisances& nuisances = scenario.nuisances;
  if (nuisances.shutter_s > 0.0 && nuisances.shutter_samples > 1) {
    std::vector<Pose> shutter;
    for (int k = 0; k < nuisances.shutter_samples; ++k) {
      const double share = static_cast<double>(k) / (nuisances.shutter_samples - 1) - 0.5;
      shutter.push_back(pose_at(scenario.path, t + share * nuisances.shutter_s));
    }
    image = motion_blur(view, scenario.camera, shutter);
  }
  return RenderedFrame{apply_nuisances(image, nuisances, t, scenario.seed, frame),
                       truth_of(scenario, view, t)};
}

std::string format_label_row(int frame, const FrameTruth& truth) {
  const std::string distance = truth.distance_m ? fmt::format("{:.4f}", *truth.distance_m) : "";
  std::string ttc;
  if (truth.ttc_s) ttc = std::isfinite(*truth.ttc_s) ? fmt::format("{:.4f}", *truth.ttc_s) : "inf";
  return fmt::format("{},{},{},{}", frame, truth.obstacle ? 1 : 0, distance, ttc);
}

std::string camera_yaml(const Scenario& scenario) {
  const auto line = [](const std::string& entry, const char* comment) {
    return comment[0] == '\0' ? entry + "\n" : fmt::format("{:<24}# {}\n", entry, comment);
  };
  std::string text = "# camera of this clip, as rendered\ncamera:\n";
  text += line(fmt::format("  height_m: {:.2f}", scenario.camera_height_m),
               "optical centre above the floor, metres");
  text += line(fmt::format("  hfov_deg: {}", decimal(scenario.camera.horizontal_fov_deg)),
               "horizontal field of view, degrees (square pixels, principal point at the image "
               "centre)");
  text += line(fmt::format("  pitch_deg: {}", decimal(scenario.pitch_deg)),
               "mounting pitch at rest: 0 level, negative looking down (the per-frame pitch is in "
               "imu.csv)");
  text += line("  roll_deg: 0.0", "");
  text += "# the danger rule this clip's labels use\ndanger:\n";
  text += line(fmt::format("  distance_m: {}", decimal(scenario.rule.danger_distance_m)),
               "obstacle when the nearest non-floor point on the path is nearer than this");
  if (scenario.rule.danger_ttc_s) {
    text += line(fmt::format("  ttc_s: {}", decimal(*scenario.rule.danger_ttc_s)),
                 "or when its time to contact is below this (omit the key when labels have no TTC "
                 "rule)");
  }
  return text;
}

void write_scenario(const Scenario& scenario, const std::filesystem::path& out_dir) {
  const std::filesystem::path dir = out_dir / clip_name(scenario);
  std::filesystem::create_directories(dir);
  const std::filesystem::path video_file = dir / "video.avi";
  cv::VideoWriter video(video_file.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                        scenario.fps, cv::Size(scenario.camera.width, scenario.camera.height));
  if (!video.isOpened())
    throw std::runtime_error(video_file.string() + ": cannot open an MJPG writer");
  std::ofstream labels = open_for_writing(dir / "labels.csv");
  std::ofstream imu = open_for_writing(dir / "imu.csv");
  std::ofstream camera = open_for_writing(dir / "camera.yaml");
  camera << camera_yaml(scenario);
  labels << "frame,obstacle,distance_m,ttc_s\n";
  imu << "t,pitch_deg,roll_deg\n";
  for (int frame = 0; frame < scenario.frames; ++frame) {
    const RenderedFrame rendered = render_frame(scenario, frame);
    video.write(rendered.image);
    labels << format_label_row(frame, rendered.truth) << '\n';
    imu << fmt::format("{:.4f},{:.2f},0.0\n", frame / scenario.fps, rendered.truth.pitch_deg);
  }
}

std::string manifest_text(const std::vector<Scenario>& clips, const std::string& comment,
                          const std::string& prefix) {
  std::string text = "# " + comment + "\nclips:\n";
  for (const Scenario& clip : clips) {
    const std::string dir = prefix + clip_name(clip);
    text += "  # " + clip.description + "\n";
    text += "  - name: " + clip_name(clip) + "\n";
    text += "    source: " + dir + "/video.avi\n";
    text += "    labels: " + dir + "/labels.csv\n";
    text += "    imu: " + dir + "/imu.csv\n";
    text += "    camera: " + dir + "/camera.yaml\n";
  }
  return text;
}

std::vector<Scenario> clips_of_seeds(const std::vector<Scenario>& suite,
                                     const std::vector<uint32_t>& seeds) {
  std::vector<Scenario> clips;
  for (const Scenario& s : suite)
    if (std::find(seeds.begin(), seeds.end(), s.seed) != seeds.end()) clips.push_back(s);
  return clips;
}

std::vector<std::filesystem::path> write_manifests(const std::vector<Scenario>& suite,
                                                   const std::vector<uint32_t>& seeds,
                                                   const std::filesystem::path& out_dir) {
  std::vector<std::filesystem::path> written;
  const auto write = [&](const std::string& file, const std::string& text) {
    const std::filesystem::path path = out_dir / file;
    std::ofstream out = open_for_writing(path);
    out << text;
    written.push_back(path);
  };
  write("manifest.yaml",
        manifest_text(suite, "Written by scenegen: every clip (seeds " + seed_list(seeds) +
                                 "), paths relative to this file."));
  const SeedSplit split = split_seeds(seeds);
  const std::vector<Scenario> tune = clips_of_seeds(suite, split.tune);
  const std::vector<Scenario> report = clips_of_seeds(suite, split.report);
  if (tune.empty() || report.empty()) {
    std::filesystem::remove(out_dir / "tune.yaml");
    std::filesystem::remove(out_dir / "report.yaml");
    return written;
  }
  write("tune.yaml",
        manifest_text(tune, "Written by scenegen: the tune side (seeds " + seed_list(split.tune) +
                                "), paths relative to this file."));
  write("report.yaml",
        manifest_text(report, "Written by scenegen: the report side (seeds " +
                                  seed_list(split.report) + "), paths relative to this file."));
  return written;
}

}  // namespace monocle::scene
