#include "descriptor.hpp"

#include <monocle/plugins/common/descriptor.hpp>
#include <monocle/sdk/agent_plugin.hpp>

#include <array>

namespace monocle::agents::floor_detection {
namespace {

using sdk::bool_param;
using sdk::double_param;
using sdk::int_param;

constexpr std::array kParams{
    double_param(keys::kActivePitch, 15.0, 0.0, 80.0, "deg",
                 "Downward pitch below which the camera does not face the floor (confidence 0)."),
    int_param(keys::kWorkingWidth, 192, 32, 1920, "px",
              "Width the gray image is area-averaged down to before analysis."),
    double_param(
        keys::kReferenceWidth, 0.4, 0.05, 1.0, nullptr,
        "Width of the bottom-centre reference strip assumed to be floor, share of the frame."),
    double_param(
        keys::kReferenceHeight, 0.2, 0.05, 0.6, nullptr,
        "Height of the bottom-centre reference strip assumed to be floor, share of the frame."),
    int_param(keys::kCellSize, 8, 2, 64, "px",
              "Side of the square cells (working pixels) the floor is described and judged in."),
    int_param(keys::kGrayBins, 8, 4, 64, "bins",
              "Bins of each cell's gray-level histogram (soft-binned)."),
    int_param(
        keys::kGradientBins, 5, 2, 12, "bins",
        "Octaves of each cell's gradient-strength histogram; the first bin holds flat pixels."),
    double_param(keys::kFlatGradient, 1.0, 0.1, 16.0, "gray levels/px",
                 "Gradient below which a working pixel counts as flat (above sensor noise after "
                 "averaging)."),
    double_param(
        keys::kShadingScale, 0.2, 0.0, 1.0, nullptr,
        "Sigma of the Gaussian that estimates shading (light falloff), share of the width; "
        "gray levels are divided by it before binning. 0 = off."),
    bool_param(
        keys::kPooling, true,
        "Average each cell's histograms with its 3x3 neighbours, so patterns coarser than a cell "
        "(tile grout) describe every cell alike."),
    double_param(keys::kNoveltyThreshold, 4.0, 0.5, 20.0, "robust z",
                 "Cell novelty (distance to the nearest floor exemplar, in MADs of the reference "
                 "cells' own novelty above their median) above which a cell is not floor."),
    double_param(keys::kMinNoveltySpread, 0.1, 0.001, 2.0, "chi-square",
                 "Least novelty scale: on a uniform floor the reference cells agree almost exactly "
                 "and their MAD alone would make shading look novel."),
    int_param(keys::kExemplarMemory, 0, 0, 30, "frames",
              "Earlier frames whose reference cells (minus outliers) remain floor exemplars."),
    double_param(keys::kMinObstacleShare, 0.015, 0.0, 1.0, nullptr,
                 "Smallest non-floor blob, as a share of the cells, reported as an obstacle."),
    double_param(keys::kCameraHeight, 0.8, 0.05, 10.0, "m",
                 "Height of the camera above the floor, for the flat-floor distance of a blob's "
                 "nearest (lowest) image row."),
    double_param(keys::kVerticalFov, 46.83, 10.0, 170.0, "deg",
                 "Vertical field of view of the (pinhole) camera; the default is that of the "
                 "scene generator's 320x240, 60 deg horizontal camera."),
    double_param(
        keys::kDangerDistance, 1.5, 0.0, 100.0, "m",
        "Distance along the floor below which a blob's nearest point makes it an obstacle; "
        "farther blobs are reported as region and distance only. 0 turns the gate off "
        "(every blob is an obstacle, whatever its distance); so does a very large value."),
};

constexpr monocle_agent_descriptor kDescriptor = plugins::common::make_descriptor(
    "floor_detection", "Floor detection", "2.1.0",
    "Active when the camera looks down at the floor: learns the floor's appearance "
    "(per-cell gray-level and gradient-strength histograms) from a strip just ahead of the "
    "robot and reports the blob of cells unlike any floor exemplar that lies most in the "
    "robot's path as an obstacle lying on the floor when its nearest point, by flat-floor "
    "geometry from the pitch, camera height and field of view, is within the danger distance.",
    kParams);

}  // namespace

const monocle_agent_descriptor& floor_detection_descriptor() noexcept {
  return kDescriptor;
}

}  // namespace monocle::agents::floor_detection
