#include "monocle/messages/message_sinks.hpp"

#include "monocle/base/json_lines_writer.hpp"
#include "monocle/base/status_line.hpp"

#include <fmt/format.h>

namespace monocle {

nlohmann::json to_json(const Message& message) {
  return {{"frame", message.frame},
          {"sender", message.sender},
          {"receiver",
           message.is_broadcast() ? nlohmann::json(nullptr) : nlohmann::json(message.receiver)},
          {"performative", performative_name(message.performative)},
          {"concept", message.concept_name},
          {"value", message.value},
          {"content", message.content}};
}

namespace {

class TerminalSink final : public MessageSink {
 public:
  explicit TerminalSink(bool everything) : everything_(everything) {}
  void on_message(const Message& message) noexcept override {
    if (!everything_ && message.sender != "host") return;
    try {
      const std::string line =
          fmt::format("[msg {:>5}] {:<20} -> {:<20} {:<8} {:<10} {:6.3f} {}\n", message.frame,
                      message.sender, message.is_broadcast() ? std::string("*") : message.receiver,
                      performative_name(message.performative), message.concept_name, message.value,
                      message.content);
      status_line::write_above(line);
    } catch (...) {
    }
  }

 private:
  bool everything_;
};

class RecordingSink final : public MessageSink {
 public:
  explicit RecordingSink(const std::string& path) : writer_(path) {}
  void on_message(const Message& message) noexcept override {
    if (failure_) return;
    try {
      writer_.write(to_json(message));
    } catch (const std::exception& error) {
      try {
        failure_ = error.what();
      } catch (...) {
        failure_.emplace();  // out of memory: still failed, without the text
      }
    }
  }
  [[nodiscard]] std::optional<std::string> failure() const override { return failure_; }

 private:
  JsonLinesWriter writer_;
  std::optional<std::string> failure_;
};

}  // namespace

std::shared_ptr<MessageSink> make_terminal_sink(const std::string& verbosity) {
  return std::make_shared<TerminalSink>(verbosity == "all");
}

std::shared_ptr<MessageSink> make_recording_sink(const std::string& path) {
  return std::make_shared<RecordingSink>(path);
}

}  // namespace monocle
