// Identity and declared parameters of the appearance_distance agent.
#ifndef MONOCLE_APPEARANCE_DISTANCE_DESCRIPTOR_HPP
#define MONOCLE_APPEARANCE_DISTANCE_DESCRIPTOR_HPP

#include <monocle/agent_abi.h>

namespace monocle::agents::appearance_distance::keys {
inline constexpr const char* kTeachers = "teachers";
inline constexpr const char* kTeacherConfidence = "teacher_confidence";
inline constexpr const char* kMinSamples = "min_samples";
inline constexpr const char* kMemory = "memory_size";
inline constexpr const char* kNeighbours = "neighbours";
inline constexpr const char* kHoldOutEvery = "hold_out_every";
inline constexpr const char* kErrorWindow = "error_window";
inline constexpr const char* kZeroConfidenceError = "zero_confidence_error";
inline constexpr const char* kMostSure = "most_sure";
inline constexpr const char* kWorkingWidth = "working_width";
inline constexpr const char* kRegionWidth = "region_width_share";
inline constexpr const char* kGridColumns = "grid_columns";
inline constexpr const char* kGridRows = "grid_rows";
inline constexpr const char* kMaxDistance = "max_distance_m";
inline constexpr const char* kLearn = "learn";
}  // namespace monocle::agents::appearance_distance::keys

namespace monocle::agents::appearance_distance {

const monocle_agent_descriptor& appearance_distance_descriptor() noexcept;

}  // namespace monocle::agents::appearance_distance

#endif
