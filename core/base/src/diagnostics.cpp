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
