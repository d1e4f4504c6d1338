#include "descriptor.hpp"

#include <monocle/plugins/common/descriptor.hpp>
#include <monocle/sdk/agent_plugin.hpp>

#include <array>

namespace monocle::agents::appearance_variation {
namespace {

using sdk::double_param;
using sdk::int_param;

constexpr std::array kParams{
    double_param(keys::kThreshold, 3.0, 0.5, 8.0, "bits",
                 "Central-region gray entropy below which the view is taken for a close obstacle."),
    int_param(keys::kBins, 32, 8, 256, "bins",
              "Gray-level histogram bins; fewer bins keep a noisy plain wall's entropy low."),
    double_param(
        keys::kCentralFraction, 0.5, 0.1, 1.0, nullptr,
        "Width and height of the central region the robot heads into, as a share of the frame's."),
    int_param(
        keys::kWorkingWidth, 160, 32, 1920, "px",
        "Width aimed at when the gray image is area-averaged by a whole factor before analysis "
        "(denoises and saves time; 160: the host's small gray image is used as it is)."),
    double_param(keys::kBlurSigma, 0.8, 0.0, 5.0, "px",
                 "Gaussian blur sigma on the working image, in working pixels (0 = none)."),
    double_param(
        keys::kPlainShare, 0.45, 0.1, 1.0, nullptr,
        "Share of the central region one connected low-entropy area must cover to be an obstacle."),
    int_param(keys::kGridColumns, 16, 2, 64, "cells",
              "Columns of the cell grid searched for the low-variation region."),
    int_param(keys::kGridRows, 12, 2, 64, "cells",
              "Rows of the cell grid searched for the low-variation region."),
    double_param(keys::kSurfaceStep, 12.0, 1.0, 128.0, "gray",
                 "Largest mean gray step between neighbouring cells of one plain surface."),
    double_param(keys::kPlainGradient, 0.7, 0.05, 16.0, "gray/px",
                 "Mean gradient magnitude (working px) below which a low-entropy cell is plain; "
                 "hazy foliage has a low entropy but more small edges than this."),
    double_param(keys::kTrackWindow, 1.5, 0.2, 10.0, "s",
                 "History over which the closing speed and the growth rate are fitted."),
    double_param(keys::kCarry, 3.0, 0.0, 20.0, "s",
                 "How long a floor contact that left the view is carried forward at the last "
                 "closing speed."),
    double_param(keys::kSoftness, 0.5, 0.05, 4.0, "bits",
                 "Entropy margin over which confidence moves from even to nearly sure."),
    double_param(keys::kFloorPitchStart, 20.0, 0.0, 90.0, "deg",
                 "Downward pitch from which a known floor view starts lowering confidence."),
    double_param(
        keys::kFloorPitchFull, 45.0, 0.0, 90.0, "deg",
        "Downward pitch at which the view is a floor and confidence is at its floor value."),
};

constexpr monocle_agent_descriptor kDescriptor = plugins::common::make_descriptor(
    "appearance_variation", "Appearance variation", "2.0.0",
    "A plain surface ahead (low gray entropy and few edges) and how near it is: from "
    "where it meets the floor with the frame's camera, carried forward or from its "
    "growth when the contact is out of view. Reports distance, TTC and region; "
    "without a camera only the plain-view proxy, with low confidence.",
    kParams, MONOCLE_READS_SMALL_GRAY);

}  // namespace

const monocle_agent_descriptor& appearance_variation_descriptor() noexcept {
  return kDescriptor;
}

}  // namespace monocle::agents::appearance_variation
