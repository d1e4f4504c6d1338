// The message space: where agents and the host exchange typed messages
// (FIPA-ACL-like: sender, receiver or broadcast, performative, concept,
// content). Posting is thread-safe and never blocks on delivery; the host
// drains the space between frames, hands each message to its receivers and
// to the sinks that show or record it.
#ifndef MONOCLE_MESSAGES_MESSAGE_SPACE_HPP
#define MONOCLE_MESSAGES_MESSAGE_SPACE_HPP

#include <monocle/agent_abi.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

struct Message {
  std::string sender;    // agent id or "host"
  std::string receiver;  // agent id; empty = everyone
  monocle_performative performative = MONOCLE_INFORM;
  std::string concept_name;
  std::string content;
  double value = 0.0;
  uint64_t frame = 0;

  [[nodiscard]] bool is_broadcast() const noexcept { return receiver.empty(); }
};

const char* performative_name(monocle_performative performative) noexcept;

// The host's message to the agent whose result a decision took ("you lead"),
// posted after every frame; the adaptive scheduler keeps the leader's
// estimation fresh on the next frame.
inline constexpr const char* kLeaderConcept = "leader";
// The host's broadcast of each frame's decision; its value is the winning
// confidence x weight.
inline constexpr const char* kDecisionConcept = "decision";
// An agent's fresh distance (metres, the value), broadcast by the host under
// the agent's id beside its "obstacle" message whenever the result has a
// finite distance: the label agents that learn from others pair with that
// "obstacle" message's confidence (same sender, same frame).
inline constexpr const char* kDistanceConcept = "distance";

// Something that watches every message: the live terminal view, a recorder.
class MessageSink {
 public:
  MessageSink() = default;
  MessageSink(const MessageSink&) = delete;
  MessageSink& operator=(const MessageSink&) = delete;
  MessageSink(MessageSink&&) = delete;
  MessageSink& operator=(MessageSink&&) = delete;
  virtual ~MessageSink() = default;
  // Called on the host's main thread, in posting order. Must not throw.
  virtual void on_message(const Message& message) noexcept = 0;
  virtual void flush() noexcept {}
  // Why the sink stopped working (an output it could not write), if it did.
  [[nodiscard]] virtual std::optional<std::string> failure() const { return std::nullopt; }
};

class MessageSpace {
 public:
  // [any thread] Queues a message for delivery at the next drain().
  void post(Message message);

  // [host-main] Takes every queued message, in posting order, shows it to
  // every sink and returns it for delivery to agents.
  std::vector<Message> drain();

  // [host-main, before the run] Adds a sink.
  void add_sink(std::shared_ptr<MessageSink> sink);
  void flush_sinks() noexcept;
  // [host-main] The first sink failure, if any sink has failed.
  [[nodiscard]] std::optional<std::string> sink_failure() const;

  [[nodiscard]] uint64_t posted_count() const;

 private:
  mutable std::mutex mutex_;
  std::vector<Message> pending_;
  uint64_t posted_ = 0;
  std::vector<std::shared_ptr<MessageSink>> sinks_;
};

// Borrowed C view of a Message for on_message(); valid while `message` lives.
monocle_message to_abi(const Message& message) noexcept;

}  // namespace monocle

#endif
