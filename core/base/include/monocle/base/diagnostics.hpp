// Errors found in user input, each pinned to file:line:column, collected so
// the user sees every problem at once instead of one per run.
#ifndef MONOCLE_BASE_DIAGNOSTICS_HPP
#define MONOCLE_BASE_DIAGNOSTICS_HPP

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace monocle {

struct SourceMark {
  int line = 0;    // 1-based; 0 = unknown
  int column = 0;  // 1-based; 0 = unknown
};

struct Diagnostic {
  std::filesystem::path file;
  SourceMark mark;
  std::string message;  // what is wrong and what would be valid

  // "file:line:column: error: message" (line/column omitted when unknown).
  [[nodiscard]] std::string to_string() const;
};

using Diagnostics = std::vector<Diagnostic>;

// Thrown by loaders that found one or more problems; what() lists them all.
class InputError : public std::runtime_error {
 public:
  explicit InputError(Diagnostics diagnostics);
  [[nodiscard]] const Diagnostics& diagnostics() const noexcept { return diagnostics_; }

 private:
  Diagnostics diagnostics_;
};

// Thrown when an output (decisions, messages, summary) cannot be written:
// what() names the file and the system's reason. Never a silent loss.
class OutputError : public std::runtime_error {
 public:
  OutputError(std::filesystem::path file, const std::string& reason);
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }

 private:
  std::filesystem::path file_;
};

// Joins diagnostics one per line.
std::string format_diagnostics(const Diagnostics& diagnostics);

// How much of a piece of the user's input a message quotes: enough to
// recognise it, not a 50 MB scalar echoed whole.
inline constexpr size_t kMaxQuotedChars = 80;

// `text` in single quotes, cut after kMaxQuotedChars bytes (at a UTF-8
// character boundary) with "..." and its full length: 'abc...' (5000000 bytes).
std::string quote_input(std::string_view text);

}  // namespace monocle

#endif
