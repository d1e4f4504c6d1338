#include "monocle/base/printable_text.hpp"

#include <fmt/format.h>

namespace monocle {
namespace {

// Length of the valid UTF-8 sequence starting at text[i], or 0 if the bytes
// there are not one (overlong forms, surrogates and values past U+10FFFF
// included, as RFC 3629 says).
size_t utf8_sequence_length(std::string_view text, size_t i) noexcept {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  size_t length = 0;
  unsigned char low = 0x80;
  unsigned char high = 0xBF;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;   // no overlong forms
    if (lead == 0xED) high = 0x9F;  // no surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;  // nothing past U+10FFFF
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  for (size_t k = 1; k < length; ++k) {
    const unsigned char next = byte(i + k);
    const unsigned char min = k == 1 ? low : static_cast<unsigned char>(0x80);
    const unsigned char max = k == 1 ? high : static_cast<unsigned char>(0xBF);
    if (next < min || next > max) return 0;
  }
  return length;
}

void append_escaped(std::string& out, unsigned char byte) {
  switch (byte) {
    case '\n':
      out += "\\n";
      return;
    case '\r':
      out += "\\r";
      return;
    case '\t':
      out += "\\t";
      return;
    default:
      out += fmt::format("\\x{:02x}", byte);
  }
}

}  // namespace

std::string printable_text(std::string_view text, size_t max_bytes) {
  const std::string_view kept = text.substr(0, max_bytes);
  std::string out;
  out.reserve(kept.size());
  size_t i = 0;
  while (i < kept.size()) {
    const auto byte = static_cast<unsigned char>(kept[i]);
    if (byte < 0x80) {
      if (byte < 0x20 || byte == 0x7F) {
        append_escaped(out, byte);
      } else {
        out += static_cast<char>(byte);
      }
      ++i;
      continue;
    }
    const size_t length = utf8_sequence_length(kept, i);
    if (length == 0) {
      append_escaped(out, byte);
      ++i;
      continue;
    }
    out.append(kept.substr(i, length));
    i += length;
  }
  if (text.size() > kept.size()) {
    out += fmt::format("... ({} more bytes cut)", text.size() - kept.size());
  }
  return out;
}

std::string exception_across_abi(std::string_view call, std::string_view what) {
  return fmt::format("a C++ exception escaped {}() across the C ABI: {}", call,
                     printable_text(what));
}

}  // namespace monocle
