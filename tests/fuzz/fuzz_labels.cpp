// libFuzzer harness: a clip's labels.csv (parse_labels, what read_labels runs
// on the file's text), then the danger rule over what was read.
// Seeds: tests/fuzz/corpus/labels.
#include "fuzz_support.hpp"
#include "monocle/eval/labels.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return monocle::fuzz::parse_one(data, size, [](const std::string& text) {
    std::vector<monocle::FrameLabel> labels = monocle::parse_labels(text, "fuzz/labels.csv");
    (void)monocle::judge_by_danger_rule(labels, monocle::DangerSettings{});
  });
}
