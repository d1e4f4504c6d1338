// What the session adds to every frame from the ontology (ABI revision 2):
// the camera's intrinsics for the frame's size, the danger rule, and the
// mounting orientation when nothing else gives one.
#ifndef MONOCLE_RUN_SRC_FRAME_GEOMETRY_HPP
#define MONOCLE_RUN_SRC_FRAME_GEOMETRY_HPP

#include "monocle/ontology/ontology.hpp"

#include <monocle/agent_abi.h>

namespace monocle {

// Pinhole intrinsics for a `width` x `height` image: from the field of view
// (square pixels, principal point at the centre) or from fx (fy defaults to
// fx, the principal point to the centre), in continuous image coordinates.
[[nodiscard]] monocle_camera camera_for(const CameraSettings& camera, int width,
                                        int height) noexcept;

[[nodiscard]] monocle_danger danger_for(const DangerSettings& danger) noexcept;

}  // namespace monocle

#endif
