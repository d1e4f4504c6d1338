#include "monocle/base/input_file.hpp"

#include "monocle/base/diagnostics.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace monocle {
namespace {

std::string article(std::string_view what) {
  return std::string(what.find_first_of("aeiouAEIOU") == 0 ? "an " : "a ") + std::string(what);
}

std::string in_megabytes(std::uintmax_t bytes) {
  return std::to_string(bytes >> 20U) + " MiB";
}

}  // namespace

std::string read_input_file(const std::filesystem::path& file, std::string_view what,
                            std::string_view option, std::uintmax_t max_bytes) {
  const auto fail = [&](const std::string& message) {
    throw InputError({Diagnostic{file, {}, message}});
  };
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(file, error);
  if (!std::filesystem::exists(status)) {
    fail(std::string(what) + " file not found; check the path given to " + std::string(option));
  }
  if (std::filesystem::is_directory(status)) {
    fail("is a directory, not " + article(what) + " file; give " + std::string(option) +
         " the file itself");
  }
  if (!std::filesystem::is_regular_file(status)) {
    fail("is not a regular file (a device, a FIFO or a socket); " + std::string(option) +
         " reads " + article(what) + " file from disk");
  }
  const std::uintmax_t size = std::filesystem::file_size(file, error);
  if (!error && size > max_bytes) {
    fail("is " + in_megabytes(size) + ", more than the " + in_megabytes(max_bytes) + " " +
         article(what) + " file may have; is it the right file?");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) fail("cannot open the " + std::string(what) + " file: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) fail("cannot read the " + std::string(what) + " file");
  std::string content = std::move(text).str();
  if (content.size() > max_bytes) {  // grew while being read
    fail("is larger than the " + in_megabytes(max_bytes) + " " + article(what) + " file may have");
  }
  return content;
}

}  // namespace monocle
