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
    int_param(keys::kHueBins, 6, 0, 36, "bins",
              "Bins of each cell's hue histogram, saturation-weighted, plus one for unsaturated "
              "pixels (0 = gray only)."),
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
    int_param(keys::kExemplarMemory, 8, 0, 30, "frames",
              "Earlier frames whose reference cells (minus outliers) remain floor exemplars; "
              "a reference cell unlike all of them is an obstacle just ahead. 0 = off."),
    double_param(keys::kMinObstacleShare, 0.015, 0.0, 1.0, nullptr,
                 "Smallest non-floor blob, as a share of the cells, reported as an obstacle."),
    double_param(keys::kPathWidth, 0.6, 0.05, 10.0, "m",
                 "Width of the floor the robot sweeps ahead: the nearest non-floor cell over it "
                 "gives the distance ahead (the camera comes from the ontology's camera section)."),
    double_param(keys::kMaxRange, 10.0, 0.5, 1000.0, "m",
                 "Non-floor cells farther along the floor than this do not block (near the "
                 "horizon the floor is too compressed to tell): the column is free."),
    int_param(keys::kFreeSpaceBins, 16, 1, MONOCLE_MAX_FREE_SPACE_BINS, "bins",
              "Column bins of the reported free-space boundary."),
    double_param(keys::kTrackWindow, 1.0, 0.1, 10.0, "s",
                 "Time over which the distance ahead is fitted by a line for its closing speed "
                 "(time to contact) and carried on while the contact is below the image."),
};

constexpr monocle_agent_descriptor kDescriptor = plugins::common::make_descriptor(
    "floor_detection", "Floor detection", "3.2.0",
    "Learns the floor's appearance (per-cell gray-level and gradient-strength histograms) from "
    "a strip just ahead of the robot and, with the frame's camera, scans every image column "
    "upward for the first cell unlike the floor: its bottom edge's floor distance is the free "
    "space of that column, the nearest on the robot's path the distance ahead (obstacle by the "
    "danger rule). At any pitch that shows the floor; without a camera, active only when "
    "looking down, and without distances.",
    kParams, MONOCLE_READS_COLOUR);

}  // namespace

const monocle_agent_descriptor& floor_detection_descriptor() noexcept {
  return kDescriptor;
}

}  // namespace monocle::agents::floor_detection
