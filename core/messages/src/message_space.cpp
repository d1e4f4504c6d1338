#include "monocle/messages/message_space.hpp"

namespace monocle {

const char* performative_name(monocle_performative performative) noexcept {
  switch (performative) {
    case MONOCLE_INFORM:
      return "inform";
    case MONOCLE_REQUEST:
      return "request";
    case MONOCLE_PROPOSE:
      return "propose";
    case MONOCLE_ACCEPT:
      return "accept";
    case MONOCLE_REJECT:
      return "reject";
    case MONOCLE_FAILURE:
      return "failure";
  }
  return "unknown";
}

void MessageSpace::post(Message message) {
  const std::lock_guard lock(mutex_);
  pending_.push_back(std::move(message));
  ++posted_;
}

std::vector<Message> MessageSpace::drain() {
  std::vector<Message> taken;
  {
    const std::lock_guard lock(mutex_);
    taken.swap(pending_);
  }
  for (const Message& message : taken) {
    for (const auto& sink : sinks_) sink->on_message(message);
  }
  return taken;
}

void MessageSpace::add_sink(std::shared_ptr<MessageSink> sink) {
  sinks_.push_back(std::move(sink));
}

std::optional<std::string> MessageSpace::sink_failure() const {
  for (const auto& sink : sinks_) {
    if (std::optional<std::string> failure = sink->failure()) return failure;
  }
  return std::nullopt;
}

void MessageSpace::flush_sinks() noexcept {
  for (const auto& sink : sinks_) sink->flush();
}

uint64_t MessageSpace::posted_count() const {
  const std::lock_guard lock(mutex_);
  return posted_;
}

monocle_message to_abi(const Message& message) noexcept {
  monocle_message view{};
  view.struct_size = sizeof(view);
  view.sender = message.sender.c_str();
  view.receiver = message.is_broadcast() ? nullptr : message.receiver.c_str();
  view.performative = message.performative;
  view.concept_name = message.concept_name.c_str();
  view.content = message.content.c_str();
  view.value = message.value;
  view.frame = message.frame;
  return view;
}

}  // namespace monocle
