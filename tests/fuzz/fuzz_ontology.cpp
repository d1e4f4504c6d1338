// libFuzzer harness: the ontology's YAML (parse_ontology, what load_ontology
// runs on the file's text). Seeds: tests/fuzz/corpus/ontology.
#include "fuzz_support.hpp"
#include "monocle/ontology/ontology_parse.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return monocle::fuzz::parse_one(data, size, [](const std::string& text) {
    (void)monocle::parse_ontology(text, "fuzz/ontology.yaml");
  });
}
