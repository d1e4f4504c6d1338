// Turns a scenario into frames with labels, and writes the files monocle
// eval reads: video.avi, labels.csv, imu.csv per scenario and a manifest.
#ifndef MONOCLE_SCENEGEN_SEQUENCE_HPP
#define MONOCLE_SCENEGEN_SEQUENCE_HPP

#include "monocle/scenegen/scenarios.hpp"

#include <filesystem>
#include <optional>

namespace monocle::scene {

struct FrameTruth {
  bool obstacle = false;
  double central_share = 0.0;        // share of the central region that is near non-floor
  std::optional<double> distance_m;  // nearest non-floor surface in the central region
  std::optional<double> ttc_s;       // its depth / closing speed; +inf when not closing
  double pitch_deg = 0.0;
};

// Labels from one rendered view at time t on the scenario's path.
FrameTruth truth_of(const Scenario& scenario, const RenderedView& view, double t);

// Sensor nuisances (exposure, blur, noise) applied to a rendered image;
// deterministic for (seed, frame).
cv::Mat apply_nuisances(const cv::Mat& clean, const Nuisances& nuisances, double t, uint32_t seed,
                        int frame);

struct RenderedFrame {
  cv::Mat image;  // what the camera delivers
  FrameTruth truth;
};

RenderedFrame render_frame(const Scenario& scenario, int frame, uint32_t seed);

// Writes DIR/<name>/{video.avi,labels.csv,imu.csv}. Throws std::runtime_error
// naming the file when it cannot be written.
void write_scenario(const Scenario& scenario, const std::filesystem::path& out_dir, uint32_t seed);

// DIR/manifest.yaml listing the scenarios with paths relative to DIR.
void write_manifest(const std::vector<Scenario>& scenarios, const std::filesystem::path& out_dir);

std::string format_label_row(int frame, const FrameTruth& truth);

}  // namespace monocle::scene

#endif
