#include "descriptor.hpp"

#include <monocle/plugins/common/descriptor.hpp>
#include <monocle/sdk/agent_plugin.hpp>

#include <array>

namespace monocle::agents::optical_flow {
namespace {

using sdk::choice_param;
using sdk::double_param;
using sdk::int_param;

constexpr std::array<const char*, 4> kTtcMethods{ttc_methods::kPerObject, ttc_methods::kRobustFit,
                                                 ttc_methods::kPerVectorCentre, nullptr};

constexpr std::array kParams{
    choice_param(keys::kTtcMethod, ttc_methods::kPerObject, kTtcMethods.data(),
                 "per_object: the flow field split into independently expanding regions "
                 "(sequential robust similarity fits), the one on the path with the smallest "
                 "time to contact reported; robust_fit: one RANSAC similarity fit of the whole "
                 "field; per_vector_centre: the paper's TTC per vector with the image centre as "
                 "focus of expansion"),
    int_param(keys::kMaxRegions, 4, 1, 12, "regions",
              "per_object only: sequential similarity fits per frame (the dominant motion, "
              "then each next one among the points left)"),
    int_param(keys::kMinRegionPoints, 8, 4, 1000, "points",
              "per_object only: fewer connected inliers than this make no region"),
    double_param(keys::kObstacleVectorShare, 0.3, 0.01, 1.0, "share",
                 "per_vector_centre only: share of tracked vectors whose TTC must be below "
                 "the danger rule's ttc_s to declare an obstacle"),
    double_param(keys::kMinCentreRadius, 10.0, 0.0, 1000.0, "px",
                 "per_vector_centre only: vectors this close to the image centre carry no "
                 "usable radial expansion and are ignored"),
    int_param(keys::kTrackWidth, 0, 0, 4096, "px",
              "0: corners are found and tracked on the full frame; else on the gray image "
              "area-averaged by the whole factor nearest to frame width / this (320: 1280x720 "
              "at 320x180), for a fraction of the cost on large frames, measured less accurate "
              "(docs/agents-optical-flow.md); every *_px parameter is in the tracked pixels"),
    int_param(keys::kMaxCorners, 300, 16, 2000, "points",
              "cap on the number of tracked FAST corners"),
    double_param(keys::kRedetectBelow, 0.6, 0.0, 1.0, "share of max_corners",
                 "FAST runs again to top up the points when fewer than this share survive"),
    int_param(keys::kFastThreshold, 20, 5, 120, "gray levels",
              "initial FAST threshold; adapted between detections to yield enough corners"),
    int_param(keys::kLkWindow, 15, 5, 61, "px",
              "Lucas-Kanade search window side; small enough that a window on an object "
              "seldom straddles its outline (which drags the track towards the background)"),
    int_param(keys::kLkLevels, 3, 0, 6, "levels", "pyramid levels above the full image"),
    double_param(keys::kFbMaxError, 1.0, 0.0, 20.0, "px",
                 "forward-backward tracking check: a point whose back-tracked position misses "
                 "its start by more than this is dropped (0 disables the check)"),
    double_param(keys::kRansacThreshold, 2.0, 0.05, 20.0, "px",
                 "robust fit: largest reprojection error of an inlier"),
    int_param(keys::kMinInliers, 12, 4, 1000, "points",
              "fewer fit inliers than this means no estimate for the frame"),
    int_param(keys::kFullSupportPoints, 60, 4, 2000, "points",
              "inlier count at which point support no longer limits confidence"),
    double_param(keys::kMaxTtc, 100.0, 1.0, 100000.0, "s",
                 "longer times to contact are reported as infinite (not approaching): the "
                 "expansion is then below what tracking noise can resolve"),
    double_param(keys::kMaxGap, 1.0, 0.01, 60.0, "s",
                 "a processed frame further than this from the previous one restarts tracking "
                 "instead of matching across the gap"),
    double_param(keys::kBaseline, 0.2, 0.0, 2.0, "s",
                 "expansion is measured between each point's position at least this long ago "
                 "(at most twice as long) and now, not over one frame interval: more growth "
                 "to measure, and an object tells itself from its background (0: frame pairs)"),
    int_param(keys::kAnalysisWidth, 160, 32, 1920, "px",
              "evaluate_confidence measures texture on the gray image area-averaged by the whole "
              "factor nearest to this width (160: the host's small gray image)"),
    double_param(keys::kGradientThreshold, 4.0, 0.5, 255.0, "gray levels/px",
                 "a downscaled pixel counts as textured when |dI/dx|+|dI/dy| exceeds this"),
    double_param(keys::kTextureShareFull, 0.15, 0.005, 1.0, "share",
                 "share of textured pixels at which texture no longer limits confidence"),
    double_param(keys::kConfidenceFloor, 0.0, 0.0, 1.0, "probability",
                 "confidence reported when the scene gives flow nothing to work with"),
    double_param(keys::kConfidenceCeiling, 0.95, 0.0, 1.0, "probability",
                 "confidence reported with ideal texture and tracking"),
    double_param(keys::kFloorPitchStart, 20.0, 0.0, 90.0, "deg",
                 "downward camera pitch (when known) from which confidence starts to fall: "
                 "looking at the floor, flow sees the floor pass by, not an obstacle ahead"),
    double_param(keys::kFloorPitchFull, 45.0, 0.0, 90.0, "deg",
                 "downward camera pitch at which confidence reaches confidence_floor"),
    double_param(keys::kFloorMaxDistance, 6.0, 0.5, 100.0, "m",
                 "floor speed: tracked points whose floor position is farther than this are "
                 "not used (one pixel there is too much floor)"),
    int_param(keys::kFloorMinPoints, 12, 3, 1000, "points",
              "floor speed: fewer floor points agreeing on one planar motion means no speed"),
    double_param(keys::kFloorTolerance, 0.25, 0.01, 2.0, "share",
                 "floor speed: a floor point agrees when its displacement is within this share "
                 "of the forward displacement (plus tracking noise) of the fitted motion"),
    double_param(keys::kFloorNoise, 1.0, 0.0, 20.0, "px",
                 "floor speed: tracking error allowed on top of floor_tolerance, as the floor "
                 "distance it makes at each point"),
    double_param(keys::kFloorSpeedWindow, 0.2, 0.0, 10.0, "s",
                 "floor speed: median of the measurements over this window"),
    double_param(keys::kMinMovingSpeed, 0.05, 0.0, 10.0, "m/s",
                 "below this floor speed the camera counts as stopped: no distance from TTC"),
    int_param(keys::kFloorFullSupport, 60, 3, 2000, "points",
              "floor points at which a floor speed is as good as a measured one for confidence"),
    double_param(keys::kDistanceConfidenceGain, 0.0, 0.0, 1.0, "share",
                 "with a distance (a measured speed, or a fully supported floor speed) "
                 "confidence closes this share of its gap to confidence_ceiling"),
};

constexpr monocle_agent_descriptor kDescriptor = plugins::common::make_descriptor(
    "optical_flow", "Optical flow time to contact", "2.0.0",
    "Tracks FAST corners with pyramidal Lucas-Kanade between processed frames and estimates "
    "time to contact from the expansion of the flow field: per expanding region (the one on the "
    "path that is soonest reached, with its focus of expansion), one robust similarity fit of "
    "the whole field, or the paper's per-vector TTC about the image centre; obstacle by the "
    "frame's danger rule (distance = speed x TTC, the speed measured or, without it, from "
    "the floor's flow and the camera height). Confident "
    "in well-textured scenes where tracking succeeds; not on plain walls.",
    kParams, MONOCLE_READS_SMALL_GRAY);

}  // namespace

const monocle_agent_descriptor& optical_flow_descriptor() noexcept {
  return kDescriptor;
}

}  // namespace monocle::agents::optical_flow
