#include "monocle/base/json_lines_writer.hpp"

#include "monocle/base/diagnostics.hpp"

#include <cerrno>
#include <cstring>

namespace monocle {

void JsonLinesWriter::FileCloser::operator()(std::FILE* file) const noexcept {
  if (file != nullptr && file != stdout) std::fclose(file);
}

JsonLinesWriter::JsonLinesWriter(const std::string& path) : path_(path) {
  if (path == "-") {
    file_.reset(stdout);
    return;
  }
  file_.reset(std::fopen(path.c_str(), "w"));
  if (!file_) {
    throw InputError({Diagnostic{path,
                                 {},
                                 std::string("cannot write the output file: ") +
                                     std::strerror(errno) + "; check that its folder exists"}});
  }
}

JsonLinesWriter::~JsonLinesWriter() {
  if (file_) std::fflush(file_.get());
}

void JsonLinesWriter::write(const nlohmann::json& line) {
  if (failed_) throw OutputError(display_name(), "an earlier write failed");
  buffer_.clear();
  buffer_ = line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  buffer_ += '\n';
  // Flushed per line so an interrupted run keeps every line; both the write
  // and the flush are checked (a full disk shows up at the flush).
  errno = 0;
  const size_t written = std::fwrite(buffer_.data(), 1, buffer_.size(), file_.get());
  if (written != buffer_.size() || std::fflush(file_.get()) != 0) {
    failed_ = true;
    throw OutputError(display_name(), errno != 0 ? std::strerror(errno) : "short write");
  }
  ++lines_;
}

}  // namespace monocle
