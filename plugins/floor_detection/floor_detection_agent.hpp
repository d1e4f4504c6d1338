// floor_detection: when the camera faces the floor, find what lies on it.
// Confidence follows the camera's downward pitch (the paper's floor agent);
// detection is appearance-based ground detection (floor_appearance_model.hpp).
// Method, parameters and formulas: docs/agents-floor-detection.md.
#ifndef MONOCLE_FLOOR_DETECTION_AGENT_HPP
#define MONOCLE_FLOOR_DETECTION_AGENT_HPP

#include "floor_appearance_model.hpp"

#include <monocle/plugins/common/working_image.hpp>
#include <monocle/sdk/agent_plugin.hpp>

#include <optional>

namespace monocle::agents::floor_detection {

struct Settings {
  double active_pitch_deg;
  int working_width;
  double reference_width_share;
  double reference_height_share;
  AppearanceModelSettings model;
  double match_threshold;
  double min_obstacle_share;

  static Settings from(const sdk::Params& params);
};

// Probability that the camera sees the floor the way the agent needs, from
// the downward pitch alone; 0 when the orientation is unknown.
[[nodiscard]] double floor_view_confidence(const Settings& settings,
                                           std::optional<double> downward_pitch_deg);

class FloorDetectionAgent final : public sdk::Agent {
 public:
  FloorDetectionAgent(const sdk::Host& host, const sdk::Params& params);

  float evaluate_confidence(const monocle_frame& frame) override;
  void process(const monocle_frame& frame, sdk::Result& result) override;

 private:
  [[nodiscard]] cv::Rect reference_region(const cv::Size& size) const;

  sdk::Host host_;
  Settings settings_;
  plugins::common::WorkingImage working_;
  FloorAppearanceModel model_;
  cv::Mat not_floor_;     // per cell, 255 = does not look like the floor
  cv::Mat reference_cells_;  // per cell, 255 = inside the reference strip
  cv::Mat labels_, stats_, centroids_;
};

}  // namespace monocle::agents::floor_detection

#endif
