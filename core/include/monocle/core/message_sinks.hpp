// Sinks that make the message space visible: a live terminal view and a
// JSONL recorder.
#ifndef MONOCLE_CORE_MESSAGE_SINKS_HPP
#define MONOCLE_CORE_MESSAGE_SINKS_HPP

#include "decision_writer.hpp"
#include "message_space.hpp"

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
