// How sure the optical_flow agent is that its obstacle answer is right.
//
// One meaning across agents: the probability that the answer for this frame
// is right. Flow is only as good as (a) the texture it can lock on to and
// (b) how consistently the tracked points agree on one motion, so
//
//   texture_quality  = min(1, textured_share / texture_share_full)
//                      * forward_view_quality (1 - ramp of the downward pitch)
//   tracking_quality = (inliers / attempted) * min(1, inliers / full_support_points)
//   scene confidence (evaluate_confidence) = floor + (ceiling - floor) * texture_quality
//   result confidence (process)            = floor + (ceiling - floor)
//                                            * texture_quality * tracking_quality
//
// inliers / attempted is the share of points that both survived tracking and
// agree with the fitted motion; the support term stops a fit to a handful of
// points from looking certain.
#ifndef MONOCLE_PLUGINS_OPTICAL_FLOW_FLOW_CONFIDENCE_HPP
#define MONOCLE_PLUGINS_OPTICAL_FLOW_FLOW_CONFIDENCE_HPP

#include "settings.hpp"

#include <monocle/agent_abi.h>

namespace monocle::agents::optical_flow {

double texture_quality(double textured_share, const ConfidenceSettings& settings);
// 1 for a level (or unknown) camera, falling to 0 as it pitches down to the
// floor: scales texture quality, since a floor view is not flow's scene.
double forward_view_quality(const monocle_frame& frame, const ConfidenceSettings& settings);
double tracking_quality(int attempted, int inliers, const ConfidenceSettings& settings);
double scene_confidence(double texture_q, const ConfidenceSettings& settings);
double result_confidence(double texture_q, double tracking_q, const ConfidenceSettings& settings);

}  // namespace monocle::agents::optical_flow

#endif
