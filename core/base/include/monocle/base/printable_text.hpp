// Text from a plugin (a log line, an error text, a message's content) made
// safe to show: a plugin must not be able to forge the host's own log lines
// (a newline, then a fake "[error]" line), drive the terminal (ANSI escape
// codes), break a JSON writer (invalid UTF-8) or flood the log (a 1 MB line).
#ifndef MONOCLE_BASE_PRINTABLE_TEXT_HPP
#define MONOCLE_BASE_PRINTABLE_TEXT_HPP

#include <cstddef>
#include <string>
#include <string_view>

namespace monocle {

// The most bytes of plugin text kept in one log line or error text.
inline constexpr size_t kMaxPluginTextBytes = 4096;

// `text` with every control character escaped as C does (\n, \r, \t, \xNN,
// so ESC is \x1b), every byte that is not part of valid UTF-8 as \xNN, and
// anything past `max_bytes` of the input cut, saying how much was cut.
// Valid UTF-8 text without control characters comes back unchanged.
[[nodiscard]] std::string printable_text(std::string_view text,
                                         size_t max_bytes = kMaxPluginTextBytes);

// The error text of a call into a plugin that let a C++ exception escape
// across the C ABI (the SDK catches them; a plugin written against the raw
// ABI may not), in process and in a runner alike.
[[nodiscard]] std::string exception_across_abi(std::string_view call, std::string_view what);

}  // namespace monocle

#endif
