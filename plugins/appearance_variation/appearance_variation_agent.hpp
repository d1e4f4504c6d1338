// appearance_variation: a close, feature-poor obstacle (a plain wall) shows
// little gray-level variation, so low Shannon entropy of the region ahead
// means "obstacle" (the paper's appearance variation agent, section 5).
// Method, parameters and the confidence formula: docs/agents-appearance-variation.md.
#ifndef MONOCLE_APPEARANCE_VARIATION_AGENT_HPP
#define MONOCLE_APPEARANCE_VARIATION_AGENT_HPP

#include "low_variation_region.hpp"
#include "settings.hpp"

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
  std::optional<LowVariationArea> area;  // low-entropy cells covering the centre
  int low_cells = 0;
  // Evidence that a plain surface fills the way ahead, 0..1 (see docs).
  double support = 0.0;
  bool obstacle = false;
};

// Evidence of a plain surface ahead from the two cues: the central region's
// entropy below the threshold, or one low-entropy area covering the centre.
[[nodiscard]] double plain_surface_support(const Settings& settings, double central_bits,
                                           double central_share);

// Confidence that the obstacle answer is right, from the support and, when
// known, how far the camera looks down (see docs for the formula).
[[nodiscard]] float appearance_confidence(const Settings& settings, double support,
                                          std::optional<double> downward_pitch_deg);

class AppearanceVariationAgent final : public sdk::Agent {
 public:
  AppearanceVariationAgent(const sdk::Host& host, const sdk::Params& params);

  float evaluate_confidence(const monocle_frame& frame) override;
  void process(const monocle_frame& frame, sdk::Result& result) override;

 private:
  // Analyses `frame` unless it is the one analysed last. False: no image.
  bool analyse(const monocle_frame& frame);
  [[nodiscard]] cv::Rect central_region() const;

  sdk::Host host_;
  Settings settings_;
  plugins::common::WorkingImage working_;
  plugins::common::GrayEntropy entropy_;
  LowVariationRegionFinder region_finder_;
  Analysis analysis_;
  std::optional<uint64_t> analysed_sequence_;
};

}  // namespace monocle::agents::appearance_variation

#endif
