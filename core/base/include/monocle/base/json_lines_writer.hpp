// Writes one JSON object per line (JSON Lines) to a file or stdout. Every
// line is flushed as it is written, so an interrupted run leaves a valid file
// holding every line written so far. Used for decisions and the message
// space recording alike.
#ifndef MONOCLE_BASE_JSON_LINES_WRITER_HPP
#define MONOCLE_BASE_JSON_LINES_WRITER_HPP

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

namespace monocle {

class JsonLinesWriter {
 public:
  // "-" = stdout. Throws InputError naming the path when it cannot be opened.
  explicit JsonLinesWriter(const std::string& path);
  JsonLinesWriter(const JsonLinesWriter&) = delete;
  JsonLinesWriter& operator=(const JsonLinesWriter&) = delete;
  JsonLinesWriter(JsonLinesWriter&&) = delete;
  JsonLinesWriter& operator=(JsonLinesWriter&&) = delete;
  ~JsonLinesWriter();

  // Writes and flushes one line. Throws OutputError naming the file when the
  // line cannot be written whole (full disk, closed pipe, ...); every later
  // call throws too.
  void write(const nlohmann::json& line);
  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] uint64_t lines() const noexcept { return lines_; }

 private:
  // How errors name the output: the path, or "standard output" for "-".
  [[nodiscard]] std::string display_name() const {
    return path_ == "-" ? std::string("standard output") : path_;
  }

  struct FileCloser {
    void operator()(std::FILE* file) const noexcept;
  };
  std::string path_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  std::string buffer_;
  uint64_t lines_ = 0;
  bool failed_ = false;
};

}  // namespace monocle

#endif
