// The message space's sink for an embedding program's callback
// (Options::on_message): each message, as the public struct, on the host
// thread; what the callback throws stays out of the run.
#ifndef MONOCLE_HOST_SRC_MESSAGE_FORWARDING_HPP
#define MONOCLE_HOST_SRC_MESSAGE_FORWARDING_HPP

#include "monocle/host/host.hpp"
#include "monocle/messages/message_space.hpp"

#include <memory>

namespace monocle::host {

std::shared_ptr<MessageSink> make_forwarding_sink(MessageHandler handler);

}  // namespace monocle::host

#endif
