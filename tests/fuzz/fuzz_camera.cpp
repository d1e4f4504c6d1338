// libFuzzer harness: a camera sidecar's YAML (parse_camera_file, what
// load_camera_file runs on the file's text: the `camera` and `danger`
// sections of --camera and of a manifest's camera key). Seeds:
// tests/fuzz/corpus/camera.
#include "fuzz_support.hpp"
#include "monocle/ontology/ontology_parse.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return monocle::fuzz::parse_one(data, size, [](const std::string& text) {
    (void)monocle::parse_camera_file(text, "fuzz/camera.yaml");
  });
}
