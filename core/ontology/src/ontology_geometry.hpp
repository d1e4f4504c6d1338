// The 'camera' and 'danger' sections, shared by the ontology and by the
// camera sidecar files of evaluation clips (the same keys, the same checks).
#ifndef MONOCLE_ONTOLOGY_SRC_ONTOLOGY_GEOMETRY_HPP
#define MONOCLE_ONTOLOGY_SRC_ONTOLOGY_GEOMETRY_HPP

#include "monocle/ontology/ontology.hpp"

#include "ontology_yaml.hpp"

#include <array>
#include <string_view>

namespace monocle::ontology_geometry {

inline constexpr std::array<std::string_view, 12> kCameraKeys{
    "height_m",    "hfov_deg",     "fx", "fy", "cx",        "cy",
    "image_width", "image_height", "k1", "k2", "pitch_deg", "roll_deg"};
inline constexpr std::array<std::string_view, 2> kDangerKeys{"distance_m", "ttc_s"};

// Reads a 'camera' section; reports every problem through `reader`.
CameraSettings read_camera(const ontology_yaml::Entry& section, ontology_yaml::Reader& reader);

// Reads a 'danger' section over `defaults` (keys left out keep them).
DangerSettings read_danger(const ontology_yaml::Entry& section, const DangerSettings& defaults,
                           ontology_yaml::Reader& reader);

}  // namespace monocle::ontology_geometry

#endif
