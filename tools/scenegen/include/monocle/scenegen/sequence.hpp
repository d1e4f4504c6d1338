// Turns a scenario into frames with labels, and writes the files monocle
// eval reads: video.avi, labels.csv, imu.csv, camera.yaml per clip and the
// manifests (all clips, and the tune and report sides).
#ifndef MONOCLE_SCENEGEN_SEQUENCE_HPP
#define MONOCLE_SCENEGEN_SEQUENCE_HPP

#include "monocle/scenegen/scenarios.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace monocle::scene {

struct FrameTruth {
  bool obstacle = false;
  double central_share = 0.0;        // share of the central region that is non-floor nearer than
                                     // the danger distance
  std::optional<double> distance_m;  // the surface distance (ObstacleRule); empty when non-floor
                                     // surfaces cover less than the share of the central region
  std::optional<double> ttc_s;       // distance / the camera's speed along its optical axis;
                                     // +inf when not closing
  double pitch_deg = 0.0;
};

// Labels from one rendered view at time t on the scenario's path.
FrameTruth truth_of(const Scenario& scenario, const RenderedView& view, double t);

// The sensor gain at time t: the slow swing, the drift and the light step.
double exposure_gain(const Nuisances& nuisances, double t);

// Sensor nuisances (exposure, blur, noise) applied to a rendered image;
// deterministic for (seed, frame).
cv::Mat apply_nuisances(const cv::Mat& clean, const Nuisances& nuisances, double t, uint32_t seed,
                        int frame);

struct RenderedFrame {
  cv::Mat image;  // what the camera delivers (motion blur, then the sensor's nuisances)
  FrameTruth truth;
};

// Frame `frame` of the scenario, deterministic for its seed.
RenderedFrame render_frame(const Scenario& scenario, int frame);

// DIR/<clip>/camera.yaml: the camera as rendered and the danger rule of the labels.
std::string camera_yaml(const Scenario& scenario);

// Writes DIR/<clip>/{video.avi,labels.csv,imu.csv,camera.yaml}. Throws
// std::runtime_error naming the file when it cannot be written.
void write_scenario(const Scenario& scenario, const std::filesystem::path& out_dir);

// A manifest for `monocle eval` listing the clips, their paths prefixed by
// `prefix` (relative to the manifest's folder), after a comment line.
std::string manifest_text(const std::vector<Scenario>& clips, const std::string& comment,
                          const std::string& prefix = "");

// The clips of `suite` whose seed is in `seeds`.
std::vector<Scenario> clips_of_seeds(const std::vector<Scenario>& suite,
                                     const std::vector<uint32_t>& seeds);

// DIR/manifest.yaml (every clip) and, when both sides have a seed, DIR/tune.yaml
// and DIR/report.yaml (split_seeds of `seeds`); a side without clips has its
// file removed rather than left stale. Returns the files written.
std::vector<std::filesystem::path> write_manifests(const std::vector<Scenario>& suite,
                                                   const std::vector<uint32_t>& seeds,
                                                   const std::filesystem::path& out_dir);

std::string format_label_row(int frame, const FrameTruth& truth);

}  // namespace monocle::scene

#endif
