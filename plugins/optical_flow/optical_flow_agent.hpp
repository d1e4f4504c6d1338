// The optical_flow agent: FAST corners, pyramidal Lucas-Kanade between
// processed frames, time to contact from the expansion of the flow field,
// per expanding region by default, and `obstacle` by the frame's danger rule.
#ifndef MONOCLE_PLUGINS_OPTICAL_FLOW_OPTICAL_FLOW_AGENT_HPP
#define MONOCLE_PLUGINS_OPTICAL_FLOW_OPTICAL_FLOW_AGENT_HPP

#include "centre_votes.hpp"
#include "expanding_regions.hpp"
#include "expansion_fit.hpp"
#include "feature_tracker.hpp"
#include "floor_speed.hpp"
#include "settings.hpp"
#include "texture_meter.hpp"
#include "track_anchors.hpp"
#include "tracking_image.hpp"

#include <monocle/sdk/agent_plugin.hpp>

#include <cstdint>
#include <optional>
#include <vector>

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
  // What one method makes of the tracked pairs.
  struct Estimate {
    bool known = false;  // false: no answer (confidence ~0)
    double ttc_s = 0.0;  // infinite: nothing on the path is closing
    // per_vector_centre decides by its share of vectors, not by one TTC.
    std::optional<bool> vector_vote;
    std::optional<cv::Rect> region;
    std::optional<cv::Point2d> focus_of_expansion;
    int supporting_points = 0;  // points that agree with the answer
  };

  // Textured share of `frame`, measured once per frame even when both
  // evaluate_confidence() and process() ask for it.
  double textured_share_of(const monocle_frame& frame);
  Estimate per_object(double dt_s, const cv::Size& image_size, sdk::Result& result);
  // The floor speed from this frame's pairs, when the frame has a camera
  // (also reported as diagnostic values).
  FloorSpeed floor_speed_of(const monocle_frame& frame, double baseline_s, sdk::Result& result);
  Estimate whole_frame(double dt_s, const cv::Size& image_size, double ttc_rule_s,
                       sdk::Result& result);
  // The diagnostic values foe_x, foe_y: a focus of expansion in frame pixels.
  void add_focus_values(const cv::Point2d& focus, sdk::Result& result) const;

  sdk::Host host_;
  Settings settings_;
  TextureMeter texture_meter_;
  // Estimates work in its pixels (the sizes, the regions, the focus of
  // expansion) and are brought back to frame pixels when reported.
  TrackingImage tracking_;
  FeatureTracker tracker_;
  ExpansionFitter fitter_;
  ExpandingRegionFinder region_finder_;
  CentreVoter centre_voter_;
  TrackAnchors anchors_;
  FloorSpeedEstimator floor_speed_;
  // The pairs TTC is measured on: anchored positions and positions now.
  std::vector<cv::Point2f> pair_from_;
  std::vector<cv::Point2f> pair_to_;
  double reference_time_s_ = 0.0;
  std::optional<std::uint64_t> measured_sequence_;
  double measured_share_ = 0.0;
};

}  // namespace monocle::agents::optical_flow

#endif
