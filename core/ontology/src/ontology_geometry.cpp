#include "ontology_geometry.hpp"

#include <algorithm>

namespace monocle::ontology_geometry {
namespace {

using ontology_yaml::Entry;
using ontology_yaml::Reader;
using ontology_yaml::Scope;

// Bounds that catch unit mistakes (millimetres for metres, radians for
// degrees) without ruling out any real camera.
constexpr double kMaxHeight = 50.0;
constexpr double kMaxFocal = 1e5;
constexpr double kMaxPrincipal = 1e5;
constexpr int kMaxImageSide = 65536;  // beyond any sensor, and printed plainly in errors
constexpr double kMaxDistortion = 5.0;
constexpr double kMaxDanger = 1000.0;
constexpr double kMaxTtc = 600.0;

bool has(const std::vector<Entry>& entries, std::string_view key) {
  return std::any_of(entries.begin(), entries.end(),
                     [&](const Entry& entry) { return entry.key == key; });
}

}  // namespace

CameraSettings read_camera(const Entry& section, Reader& reader) {
  CameraSettings camera;
  if (!reader.expect_mapping(section.value, section.value_mark, "section 'camera'", kCameraKeys)) {
    return camera;
  }
  const Scope scope{"section 'camera'"};
  const std::vector<Entry> entries = reader.entries(section.value, scope, kCameraKeys);
  for (const Entry& entry : entries) {
    const std::string& key = entry.key;
    if (key == "height_m") {
      camera.height_m = reader.read_number(entry, scope, 0.01, kMaxHeight).value_or(0.0);
    } else if (key == "hfov_deg") {
      camera.hfov_deg = reader.read_number(entry, scope, 1.0, 179.0);
    } else if (key == "fx") {
      camera.fx = reader.read_number(entry, scope, 1.0, kMaxFocal);
    } else if (key == "fy") {
      camera.fy = reader.read_number(entry, scope, 1.0, kMaxFocal);
    } else if (key == "cx") {
      camera.cx = reader.read_number(entry, scope, 0.0, kMaxPrincipal);
    } else if (key == "cy") {
      camera.cy = reader.read_number(entry, scope, 0.0, kMaxPrincipal);
    } else if (key == "image_width") {
      camera.image_width = reader.read_int(entry, scope, 1, kMaxImageSide);
    } else if (key == "image_height") {
      camera.image_height = reader.read_int(entry, scope, 1, kMaxImageSide);
    } else if (key == "k1") {
      camera.k1 = reader.read_number(entry, scope, -kMaxDistortion, kMaxDistortion).value_or(0.0);
    } else if (key == "k2") {
      camera.k2 = reader.read_number(entry, scope, -kMaxDistortion, kMaxDistortion).value_or(0.0);
    } else if (key == "pitch_deg") {
      camera.pitch_deg = reader.read_number(entry, scope, -90.0, 90.0);
    } else if (key == "roll_deg") {
      camera.roll_deg = reader.read_number(entry, scope, -180.0, 180.0).value_or(0.0);
    }
  }
  if (!has(entries, "height_m")) {
    reader.error(section.key_mark,
                 "section 'camera' needs 'height_m', the optical centre's height above the floor "
                 "in metres");
  }
  const bool fov = has(entries, "hfov_deg");
  const bool focal = has(entries, "fx");
  if (fov == focal) {
    reader.error(section.key_mark,
                 fov ? "section 'camera' gives both 'hfov_deg' and 'fx'; keep one"
                     : "section 'camera' needs 'hfov_deg' (horizontal field of view in degrees) "
                       "or 'fx' (focal length in pixels)");
  }
  for (const std::string_view key : {"fy", "cx", "cy", "image_width", "image_height"}) {
    if (fov && has(entries, key)) {
      reader.error(section.key_mark, "section 'camera': '" + std::string(key) +
                                         "' goes with 'fx', not with 'hfov_deg'");
    }
  }
  if (has(entries, "image_width") != has(entries, "image_height")) {
    reader.error(section.key_mark,
                 "section 'camera': 'image_width' and 'image_height' go together (the size the "
                 "intrinsics were calibrated at)");
  }
  if (has(entries, "roll_deg") && !has(entries, "pitch_deg")) {
    reader.error(section.key_mark,
                 "section 'camera': 'roll_deg' needs 'pitch_deg' (the mounting orientation is "
                 "given whole or not at all)");
  }
  return camera;
}

DangerSettings read_danger(const Entry& section, const DangerSettings& defaults, Reader& reader) {
  DangerSettings danger = defaults;
  if (!reader.expect_mapping(section.value, section.value_mark, "section 'danger'", kDangerKeys)) {
    return danger;
  }
  const Scope scope{"section 'danger'"};
  for (const Entry& entry : reader.entries(section.value, scope, kDangerKeys)) {
    if (entry.key == "distance_m") {
      danger.distance_m =
          reader.read_number(entry, scope, 0.01, kMaxDanger).value_or(danger.distance_m);
    } else if (entry.key == "ttc_s") {
      // 0 turns the TTC rule off: only the distance counts.
      danger.ttc_s = reader.read_number(entry, scope, 0.0, kMaxTtc).value_or(danger.ttc_s);
    }
  }
  return danger;
}

}  // namespace monocle::ontology_geometry
