// What every libFuzzer harness does with one input: hands it to a parser as
// text and accepts only the failure the parsers document, InputError (with
// its subclass OntologyError). Any other exception escapes and aborts, as do
// a crash, a sanitizer report or a leak: each of those is a finding.
#ifndef MONOCLE_TESTS_FUZZ_FUZZ_SUPPORT_HPP
#define MONOCLE_TESTS_FUZZ_FUZZ_SUPPORT_HPP

#include "monocle/base/diagnostics.hpp"

#include <spdlog/spdlog.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace monocle::fuzz {

template <typename Parse>
int parse_one(const uint8_t* data, size_t size, Parse parse) {
  // A parser's warnings would be printed for every one of millions of inputs.
  static const bool quiet = [] {
    spdlog::set_level(spdlog::level::off);
    return true;
  }();
  (void)quiet;
  try {
    parse(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const InputError&) {
    // Bad input, reported as documented: the expected outcome.
  }
  return 0;
}

}  // namespace monocle::fuzz

#endif
