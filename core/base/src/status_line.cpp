#include "monocle/base/status_line.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>

#include <cstdio>
#include <mutex>
#include <string>

namespace monocle::status_line {
namespace {

// "\r" back to the start of the line, ESC [ K erases from there to its end.
constexpr std::string_view kErase = "\r\033[K";

struct Line {
  std::mutex mutex;
  bool shown = false;
};

Line& line() {
  static Line the_line;
  return the_line;
}

void put(std::string_view text) {
  std::fwrite(text.data(), 1, text.size(), stderr);
}

// Called with the mutex held.
void erase_if_shown(Line& state) {
  if (!state.shown) return;
  put(kErase);
  state.shown = false;
}

class StepAroundSink final : public spdlog::sinks::sink {
 public:
  StepAroundSink() : inner_(std::make_shared<spdlog::sinks::stderr_color_sink_mt>()) {}
  void log(const spdlog::details::log_msg& message) override {
    Line& state = line();
    const std::lock_guard lock(state.mutex);
    erase_if_shown(state);
    std::fflush(stderr);
    inner_->log(message);
  }
  void flush() override { inner_->flush(); }
  void set_pattern(const std::string& pattern) override { inner_->set_pattern(pattern); }
  void set_formatter(std::unique_ptr<spdlog::formatter> formatter) override {
    inner_->set_formatter(std::move(formatter));
  }

 private:
  std::shared_ptr<spdlog::sinks::sink> inner_;
};

}  // namespace

void show(std::string_view text) {
  Line& state = line();
  const std::lock_guard lock(state.mutex);
  std::string drawn(kErase);
  drawn += text;
  put(drawn);
  std::fflush(stderr);
  state.shown = true;
}

void finish() {
  Line& state = line();
  const std::lock_guard lock(state.mutex);
  if (!state.shown) return;
  put("\n");
  std::fflush(stderr);
  state.shown = false;
}

void write_above(std::string_view text) {
  Line& state = line();
  const std::lock_guard lock(state.mutex);
  erase_if_shown(state);
  put(text);
  std::fflush(stderr);
}

std::shared_ptr<spdlog::sinks::sink> make_stderr_log_sink() {
  return std::make_shared<StepAroundSink>();
}

}  // namespace monocle::status_line
