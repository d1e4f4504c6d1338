// Reading the ontology file: YAML into typed structs, every structural
// problem (unknown keys, wrong types, out-of-range values) reported at once
// with file:line:column, without knowing any plugin.
#ifndef MONOCLE_ONTOLOGY_ONTOLOGY_PARSE_HPP
#define MONOCLE_ONTOLOGY_ONTOLOGY_PARSE_HPP

#include "monocle/base/diagnostics.hpp"
#include "monocle/ontology/ontology.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace monocle {

// Thrown by load_ontology/parse_ontology when the file is a YAML mapping
// but has structural errors: carries what could be read, so the caller can
// still check the agents' parameters against their plugins and report those
// problems together with the structural ones, all at once.
class OntologyError : public InputError {
 public:
  OntologyError(Diagnostics diagnostics, Ontology partial)
      : InputError(std::move(diagnostics)), partial_(std::move(partial)) {}
  [[nodiscard]] const Ontology& partial() const noexcept { return partial_; }

 private:
  Ontology partial_;
};

// Parses and validates the file's structure (keys, types, ranges) without
// knowing any plugin. Throws InputError listing every problem found
// (OntologyError when part of the file could be read).
Ontology load_ontology(const std::filesystem::path& file);

// Same, from text (for tests); `file` names it in diagnostics.
Ontology parse_ontology(const std::string& text, const std::filesystem::path& file);

// A clip's camera sidecar (camera.yaml beside an evaluation clip): the same
// 'camera' and 'danger' sections as the ontology, checked the same way, and
// nothing else.
struct CameraFile {
  std::optional<CameraSettings> camera;
  std::optional<DangerSettings> danger;
};

// Throws InputError listing every problem with file:line:column; a missing
// file is named with `given_by` (where the path came from).
CameraFile load_camera_file(const std::filesystem::path& file,
                            std::string_view given_by = "the manifest's camera key");
// The same for a camera file's text, named `file` in the diagnostics (what
// load_camera_file runs on the file's bytes; the fuzzer's entry point).
CameraFile parse_camera_file(const std::string& text, const std::filesystem::path& file);

}  // namespace monocle

#endif
