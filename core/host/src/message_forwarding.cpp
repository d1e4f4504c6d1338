#include "message_forwarding.hpp"

#include "public_records.hpp"

#include <spdlog/spdlog.h>

namespace monocle::host {
namespace {

class ForwardingSink final : public MessageSink {
 public:
  explicit ForwardingSink(MessageHandler handler) : handler_(std::move(handler)) {}

  void on_message(const monocle::Message& message) noexcept override {
    try {
      handler_(to_public(message));
    } catch (const std::exception& error) {
      spdlog::error("on_message: the program's callback threw: {}", error.what());
    } catch (...) {
      spdlog::error("on_message: the program's callback threw");
    }
  }

 private:
  MessageHandler handler_;
};

}  // namespace

std::shared_ptr<MessageSink> make_forwarding_sink(MessageHandler handler) {
  return std::make_shared<ForwardingSink>(std::move(handler));
}

}  // namespace monocle::host
