// Identity and declared parameters of the floor_detection agent.
#ifndef MONOCLE_FLOOR_DETECTION_DESCRIPTOR_HPP
#define MONOCLE_FLOOR_DETECTION_DESCRIPTOR_HPP

#include <monocle/agent_abi.h>

namespace monocle::agents::floor_detection::keys {
inline constexpr const char* kActivePitch = "active_pitch_deg";
inline constexpr const char* kWorkingWidth = "working_width";
inline constexpr const char* kReferenceWidth = "reference_width_share";
inline constexpr const char* kReferenceHeight = "reference_height_share";
inline constexpr const char* kCellSize = "cell_size";
inline constexpr const char* kGrayBins = "gray_bins";
inline constexpr const char* kGradientBins = "gradient_bins";
inline constexpr const char* kHueBins = "hue_bins";
inline constexpr const char* kFlatGradient = "flat_gradient";
inline constexpr const char* kShadingScale = "shading_scale";
inline constexpr const char* kPooling = "neighbour_pooling";
inline constexpr const char* kNoveltyThreshold = "novelty_threshold";
inline constexpr const char* kMinNoveltySpread = "min_novelty_spread";
inline constexpr const char* kExemplarMemory = "exemplar_memory_frames";
inline constexpr const char* kMinObstacleShare = "min_obstacle_share";
inline constexpr const char* kPathWidth = "path_width_m";
inline constexpr const char* kMaxRange = "max_range_m";
inline constexpr const char* kFreeSpaceBins = "free_space_bins";
inline constexpr const char* kTrackWindow = "track_window_s";
}  // namespace monocle::agents::floor_detection::keys

namespace monocle::agents::floor_detection {

const monocle_agent_descriptor& floor_detection_descriptor() noexcept;

}  // namespace monocle::agents::floor_detection

#endif
