// One line of status at the bottom of stderr (a progress bar), redrawn in
// place, that everything else written to stderr steps around: log messages
// and shown messages erase it first, so no text ends up glued to it. Only
// meant for a terminal; the caller decides whether stderr is one.
#ifndef MONOCLE_BASE_STATUS_LINE_HPP
#define MONOCLE_BASE_STATUS_LINE_HPP

#include <spdlog/sinks/sink.h>

#include <memory>
#include <string_view>

namespace monocle::status_line {

// [any thread] Replaces the status line with `text` (one line, no newline).
void show(std::string_view text);

// [any thread] Leaves the status line where it stands, followed by a newline,
// so later output starts below it. No-op when nothing is shown.
void finish();

// [any thread] Writes `text` (whole lines, ending in '\n') to stderr, first
// erasing the status line if one is shown; the next show() draws it again.
void write_above(std::string_view text);

// The sink the host logs through: spdlog's coloured stderr sink, erasing the
// status line before each message.
std::shared_ptr<spdlog::sinks::sink> make_stderr_log_sink();

}  // namespace monocle::status_line

#endif
