#include "monocle/base/diagnostics.hpp"

#include <sstream>

namespace monocle {

std::string Diagnostic::to_string() const {
  std::ostringstream out;
  out << file.string();
  if (mark.line > 0) {
    out << ':' << mark.line;
    if (mark.column > 0) out << ':' << mark.column;
  }
  out << ": error: " << message;
  return out.str();
}

std::string quote_input(std::string_view text) {
  // Appended piece by piece: "'" + std::string(text) trips a false -Wrestrict in g++ 12.
  std::string quoted;
  quoted += '\'';
  if (text.size() <= kMaxQuotedChars) {
    quoted += text;
    quoted += '\'';
    return quoted;
  }
  size_t cut = kMaxQuotedChars;
  // Back off continuation bytes (10xxxxxx) so no character is split.
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0U) == 0x80U) --cut;
  quoted += text.substr(0, cut);
  quoted += "...' (";
  quoted += std::to_string(text.size());
  quoted += " bytes)";
  return quoted;
}

std::string format_diagnostics(const Diagnostics& diagnostics) {
  std::string text;
  for (const Diagnostic& diagnostic : diagnostics) {
    if (!text.empty()) text += '\n';
    text += diagnostic.to_string();
  }
  return text;
}

InputError::InputError(Diagnostics diagnostics)
    : std::runtime_error(format_diagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

OutputError::OutputError(std::filesystem::path file, const std::string& reason)
    : std::runtime_error("cannot write " + file.string() + ": " + reason), file_(std::move(file)) {}

}  // namespace monocle
