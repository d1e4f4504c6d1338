// What the session adds to every frame from the ontology (ABI revision 2):
// the camera's intrinsics for the frame's size, the danger rule, and the
// mounting orientation when nothing else gives one.
#ifndef MONOCLE_RUN_SRC_FRAME_GEOMETRY_HPP
#define MONOCLE_RUN_SRC_FRAME_GEOMETRY_HPP

#include "monocle/ontology/ontology.hpp"

#include <monocle/agent_abi.h>

#include <optional>
#include <string>

namespace monocle {

// Pinhole intrinsics for a `width` x `height` image: from the field of view
// (square pixels, principal point at the centre) or from fx (fy defaults to
// fx, the principal point to the centre), in continuous image coordinates.
// Intrinsics given with the size they were calibrated at are first brought
// to `width` x `height` (intrinsics_at_size).
[[nodiscard]] monocle_camera camera_for(const CameraSettings& given, int width,
                                        int height) noexcept;

// What the user should hear about using `camera`'s intrinsics for frames of
// `width` x `height`: calibrated at another aspect ratio (scaled per axis,
// wrong if the source crops), or, without a calibrated size, a principal
// point outside the frame (calibrated at another size). None when neither.
[[nodiscard]] std::optional<std::string> camera_size_warning(const CameraSettings& camera,
                                                             int width, int height);

[[nodiscard]] monocle_danger danger_for(const DangerSettings& danger) noexcept;

}  // namespace monocle

#endif
