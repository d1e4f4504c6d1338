// appearance_variation: a plain, feature-poor surface (a wall) shows little
// gray-level variation (the paper's appearance variation agent, section 5).
// Whether it is in the way depends on how near it is: where it stands on the
// floor, seen with the frame's camera, gives its distance; carried forward or
// from its growth when that contact is out of view.
// Method, parameters and the confidence formula: docs/agents-appearance-variation.md.
#ifndef MONOCLE_APPEARANCE_VARIATION_AGENT_HPP
#define MONOCLE_APPEARANCE_VARIATION_AGENT_HPP

#include "floor_contact.hpp"
#include "low_variation_region.hpp"
#include "settings.hpp"
#include "surface_track.hpp"

#include <monocle/plugins/common/danger_rule.hpp>
#include <monocle/plugins/common/entropy.hpp>
#include <monocle/plugins/common/working_image.hpp>
#include <monocle/sdk/agent_plugin.hpp>

#include <cstdint>
#include <optional>

namespace monocle::agents::appearance_variation {

// What one frame looks like to the agent.
struct Analysis {
  double whole_bits = 0.0;               // entropy of the whole working image
  double central_bits = 0.0;             // entropy of the central region
  std::optional<LowVariationArea> area;  // plain cells covering the centre
  int low_cells = 0;
  // Evidence that a plain surface fills the way ahead, 0..1 (see docs).
  double support = 0.0;
  bool plain_ahead = false;  // one plain surface covers plain_share of the centre
  bool has_camera = false;
  std::optional<FloorContact> contact;  // with a camera and a plain surface ahead
  SurfaceEstimate estimate;
  // The distance is the bottom row's bound, and the surface rises above the
  // horizon (an upright surface, not the floor, nearer than the bound).
  bool upright_within_bound = false;
  bool obstacle = false;
  // The probability the answer is right before the view's pitch is weighed.
  double scene_confidence = 0.0;
};

// Evidence of a plain surface ahead from the two cues: the central region's
// entropy below the threshold, or one plain area covering the centre.
[[nodiscard]] double plain_surface_support(const Settings& settings, double central_bits,
                                           double central_share);

// Confidence of the plain-view proxy answer (no camera, or no distance):
// low, since a plain view may be a blank surface far away.
[[nodiscard]] double proxy_confidence(double support);

// Confidence of an answer from a surface estimate: by where the estimate
// comes from, and by how far the distance / TTC is from the danger rule's
// thresholds (an answer at the threshold is a coin toss).
[[nodiscard]] double estimate_confidence(const SurfaceEstimate& estimate,
                                         const plugins::common::DangerRule& rule, bool obstacle);

// The final confidence: `scene_confidence` lowered towards 0.1 when the
// camera is known to look down at the floor (see docs for the formula).
[[nodiscard]] float appearance_confidence(const Settings& settings, double scene_confidence,
                                          std::optional<double> downward_pitch_deg);

class AppearanceVariationAgent final : public sdk::Agent {
 public:
  AppearanceVariationAgent(const sdk::Host& host, const sdk::Params& params);

  float evaluate_confidence(const monocle_frame& frame) override;
  void process(const monocle_frame& frame, sdk::Result& result) override;

 private:
  // Analyses `frame` unless it is the one analysed last. False: no image.
  bool analyse(const monocle_frame& frame);
  // The distance part of the analysis, with the frame's camera.
  void judge_with_camera(const monocle_frame& frame, const plugins::common::FloorCamera& camera);
  [[nodiscard]] cv::Rect central_region() const;

  sdk::Host host_;
  Settings settings_;
  plugins::common::WorkingImage working_;
  plugins::common::GrayEntropy entropy_;
  LowVariationRegionFinder region_finder_;
  FloorContactScratch contact_scratch_;
  SurfaceTrack track_;
  Analysis analysis_;
  std::optional<uint64_t> analysed_sequence_;
};

}  // namespace monocle::agents::appearance_variation

#endif
