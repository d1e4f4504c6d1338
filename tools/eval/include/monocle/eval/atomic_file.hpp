// The evaluation's own files (report.json, report.md, the calibration):
// written whole or not at all, so a reader never sees half a file.
#ifndef MONOCLE_EVAL_ATOMIC_FILE_HPP
#define MONOCLE_EVAL_ATOMIC_FILE_HPP

#include <filesystem>
#include <string>
#include <string_view>

namespace monocle {

// Writes `text` to FILE.partial and renames it to `file`. Throws InputError
// naming `file` (`what` says which file it is: "report", "calibration") when
// it cannot be opened or written.
void write_file_atomically(const std::filesystem::path& file, const std::string& text,
                           std::string_view what);

}  // namespace monocle

#endif
