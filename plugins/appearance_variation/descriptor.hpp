// Identity and declared parameters of the appearance_variation agent.
#ifndef MONOCLE_APPEARANCE_VARIATION_DESCRIPTOR_HPP
#define MONOCLE_APPEARANCE_VARIATION_DESCRIPTOR_HPP

#include <monocle/agent_abi.h>

// Parameter keys, shared by the descriptor and the agent's constructor.
namespace monocle::agents::appearance_variation::keys {
inline constexpr const char* kThreshold = "entropy_threshold_bits";
inline constexpr const char* kBins = "histogram_bins";
inline constexpr const char* kCentralFraction = "central_fraction";
inline constexpr const char* kWorkingWidth = "working_width";
inline constexpr const char* kBlurSigma = "blur_sigma";
inline constexpr const char* kGridColumns = "grid_columns";
inline constexpr const char* kGridRows = "grid_rows";
inline constexpr const char* kSurfaceStep = "surface_step_gray";
inline constexpr const char* kPlainGradient = "plain_gradient_gray";
inline constexpr const char* kTrackWindow = "track_window_s";
inline constexpr const char* kCarry = "carry_forward_s";
inline constexpr const char* kPlainShare = "plain_share";
inline constexpr const char* kSoftness = "confidence_softness_bits";
inline constexpr const char* kFloorPitchStart = "floor_pitch_start_deg";
inline constexpr const char* kFloorPitchFull = "floor_pitch_full_deg";
}  // namespace monocle::agents::appearance_variation::keys

namespace monocle::agents::appearance_variation {

const monocle_agent_descriptor& appearance_variation_descriptor() noexcept;

}  // namespace monocle::agents::appearance_variation

#endif
