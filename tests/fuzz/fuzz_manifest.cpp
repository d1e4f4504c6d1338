// libFuzzer harness: the evaluation manifest's YAML (parse_manifest, what
// read_manifest runs on the file's text). Relative paths and includes resolve
// against a folder that does not exist, so an include is a missing file.
// Seeds: tests/fuzz/corpus/manifest.
#include "fuzz_support.hpp"
#include "monocle/eval/manifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return monocle::fuzz::parse_one(data, size, [](const std::string& text) {
    (void)monocle::parse_manifest(text, "/nonexistent-monocle-fuzz/manifest.yaml");
  });
}
