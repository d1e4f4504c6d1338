#include "descriptor.hpp"

#include <monocle/sdk/agent_plugin.hpp>

#include <array>

namespace {

namespace keys = monocle::agents::floor_detection::keys;
using monocle::sdk::double_param;
using monocle::sdk::int_param;

constexpr std::array kParams{
    double_param(keys::kActivePitch, 15.0, 0.0, 80.0, "deg",
                 "Downward pitch below which the camera does not face the floor (confidence 0)."),
    int_param(keys::kWorkingWidth, 192, 32, 1920, "px",
              "Width the gray image is area-averaged down to before analysis."),
    double_param(keys::kReferenceWidth, 0.4, 0.05, 1.0, nullptr,
                 "Width of the bottom-centre reference strip assumed to be floor, share of the frame."),
    double_param(keys::kReferenceHeight, 0.2, 0.05, 0.6, nullptr,
                 "Height of the bottom-centre reference strip assumed to be floor, share of the frame."),
    int_param(keys::kGrayBins, 12, 4, 64, "bins",
              "Bins of local mean gray level in the floor appearance histogram."),
    int_param(keys::kTextureBins, 8, 2, 32, "bins",
              "Bins of local gradient energy (texture) in the floor appearance histogram."),
    int_param(keys::kCellSize, 8, 2, 64, "px",
              "Side of the square cells (working pixels) floor likelihood is averaged over."),
    double_param(keys::kMatchThreshold, 0.08, 0.0, 1.0, nullptr,
                 "Cell floor likelihood (share of the reference's most common appearance) below which a cell is not floor."),
    double_param(keys::kMinObstacleShare, 0.015, 0.0, 1.0, nullptr,
                 "Smallest non-floor blob, as a share of the image, reported as an obstacle."),
    double_param(keys::kModelMemory, 0.8, 0.0, 0.99, nullptr,
                 "Weight of the floor model learnt on earlier frames against the current reference strip."),
};

constexpr monocle_agent_descriptor kDescriptor{
    sizeof(monocle_agent_descriptor),
    "floor_detection",
    "Floor detection",
    "1.0.0",
    "Active when the camera looks down at the floor: learns the floor's appearance "
    "(local gray level and texture) from a strip just ahead of the robot and reports "
    "the largest blob that does not match it as an obstacle lying on the floor.",
    kParams.data(),
    static_cast<uint32_t>(kParams.size())};

}  // namespace

const monocle_agent_descriptor& floor_detection_descriptor() { return kDescriptor; }
