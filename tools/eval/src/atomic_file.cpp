#include "monocle/eval/atomic_file.hpp"

#include "monocle/base/diagnostics.hpp"

#include <fstream>

namespace monocle {

void write_file_atomically(const std::filesystem::path& file, const std::string& text,
                           std::string_view what) {
  const std::filesystem::path partial = file.string() + ".partial";
  {
    std::ofstream out(partial);
    out << text;
    out.flush();
    if (!out) {
      throw InputError({Diagnostic{
          file,
          {},
          "cannot write the " + std::string(what) + " here; check that the folder is writable"}});
    }
  }
  std::filesystem::rename(partial, file);
}

}  // namespace monocle
