// Sinks that make the message space visible: a live terminal view and a
// JSONL recorder.
#ifndef MONOCLE_MESSAGES_MESSAGE_SINKS_HPP
#define MONOCLE_MESSAGES_MESSAGE_SINKS_HPP

#include "monocle/messages/message_space.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>

namespace monocle {

nlohmann::json to_json(const Message& message);

// Prints messages to stderr: "all" shows every message, "decisions" only the
// host's decisions and failures.
std::shared_ptr<MessageSink> make_terminal_sink(const std::string& verbosity);

// Records every message as one JSON line.
std::shared_ptr<MessageSink> make_recording_sink(const std::string& path);

}  // namespace monocle

#endif
