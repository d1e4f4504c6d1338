// libFuzzer harness: a confidence calibration file (parse_confidence_calibration,
// what load_confidence_calibration runs on the file's text; host.calibration
// of the ontology). Seeds: tests/fuzz/corpus/calibration.
#include "fuzz_support.hpp"
#include "monocle/ontology/confidence_calibration.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return monocle::fuzz::parse_one(data, size, [](const std::string& text) {
    (void)monocle::parse_confidence_calibration(text, "fuzz/calibration.yaml");
  });
}
