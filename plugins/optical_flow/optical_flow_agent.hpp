// The optical_flow agent: FAST corners, pyramidal Lucas-Kanade between
// processed frames, time to contact from the expansion of the flow field.
#ifndef MONOCLE_PLUGINS_OPTICAL_FLOW_OPTICAL_FLOW_AGENT_HPP
#define MONOCLE_PLUGINS_OPTICAL_FLOW_OPTICAL_FLOW_AGENT_HPP

#include "centre_votes.hpp"
#include "expansion_fit.hpp"
#include "feature_tracker.hpp"
#include "settings.hpp"
#include "texture_meter.hpp"

#include <monocle/sdk/agent_plugin.hpp>

#include <cstdint>
#include <optional>

namespace monocle::agents::optical_flow {

class OpticalFlowAgent final : public sdk::Agent {
 public:
  OpticalFlowAgent(const sdk::Host& host, const sdk::Params& params);

  // Texture of the frame (the paper's gradient cue), on a downscaled copy.
  float evaluate_confidence(const monocle_frame& frame) override;
  // Tracks from the previously processed frame, however long ago it was
  // (up to max_gap_s), so the host may skip frames freely.
  void process(const monocle_frame& frame, sdk::Result& result) override;

 private:
  struct Estimate {
    bool known = false;
    bool obstacle = false;
    double ttc_s = 0.0;
  };

  // Textured share of `frame`, measured once per frame even when both
  // evaluate_confidence() and process() ask for it.
  double textured_share_of(const monocle_frame& frame, const cv::Mat& gray);
  Estimate decide(const ExpansionFit& fit, double dt_s, const cv::Size& image_size,
                  sdk::Result& result);
  static void report_region(const ExpansionFit& fit, const cv::Size& image_size,
                            sdk::Result& result);

  sdk::Host host_;
  Settings settings_;
  TextureMeter texture_meter_;
  FeatureTracker tracker_;
  ExpansionFitter fitter_;
  CentreVoter centre_voter_;
  double reference_time_s_ = 0.0;
  std::optional<std::uint64_t> measured_sequence_;
  double measured_share_ = 0.0;
};

}  // namespace monocle::agents::optical_flow

#endif
