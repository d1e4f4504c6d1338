#include "live_connections.hpp"

#include "live_page.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <sstream>
#include <utility>

namespace monocle::live_detail {
namespace {

constexpr const char* kFoxgloveSubprotocol = "foxglove.websocket.v1";
constexpr size_t kMaxClientMessageBytes = size_t{64} * 1024;

// Whether the client offered the Foxglove subprotocol among its
// comma-separated Sec-WebSocket-Protocol values.
bool offers_foxglove(const http::request<http::string_body>& request) {
  std::istringstream offered{std::string(request[http::field::sec_websocket_protocol])};
  std::string protocol;
  while (std::getline(offered, protocol, ',')) {
    const auto first = protocol.find_first_not_of(' ');
    const auto last = protocol.find_last_not_of(' ');
    if (first != std::string::npos &&
        protocol.substr(first, last - first + 1) == kFoxgloveSubprotocol)
      return true;
  }
  return false;
}

std::shared_ptr<const std::string> text(const nlohmann::json& json) {
  return std::make_shared<const std::string>(
      json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

}  // namespace

void broadcast(ServerContext& context, const std::vector<LiveUpdate>& updates) {
  std::erase_if(context.clients,
                [](const std::weak_ptr<WebSocketClient>& client) { return client.expired(); });
  for (const std::weak_ptr<WebSocketClient>& weak : context.clients) {
    if (const std::shared_ptr<WebSocketClient> client = weak.lock()) {
      for (const LiveUpdate& update : updates) client->deliver(update);
    }
  }
}

HttpConnection::HttpConnection(tcp::socket socket, ServerContext& context)
    : stream_(std::move(socket)), context_(context) {}

void HttpConnection::start() {
  read();
}

void HttpConnection::read() {
  request_ = {};
  stream_.expires_after(std::chrono::seconds(30));
  http::async_read(stream_, buffer_, request_,
                   [self = shared_from_this()](beast::error_code error, size_t /*bytes*/) {
                     self->on_read(error);
                   });
}

void HttpConnection::on_read(beast::error_code error) {
  if (error) return;  // closed, timed out or not HTTP: the connection just ends
  if (websocket::is_upgrade(request_)) {
    stream_.expires_never();
    std::make_shared<WebSocketClient>(stream_.release_socket(), context_)
        ->start(std::move(request_));
    return;
  }
  respond();
}

void HttpConnection::respond() {
  const bool page =
      (request_.method() == http::verb::get || request_.method() == http::verb::head) &&
      (request_.target() == "/" || request_.target() == "/index.html");
  auto response = std::make_shared<http::response<http::string_body>>(
      page ? http::status::ok : http::status::not_found, request_.version());
  response->set(http::field::server, "monocle");
  response->set(http::field::cache_control, "no-store");
  response->keep_alive(request_.keep_alive());
  if (page) {
    response->set(http::field::content_type, "text/html; charset=utf-8");
    if (request_.method() == http::verb::get) response->body() = std::string(live_page_html());
  } else {
    response->set(http::field::content_type, "text/plain; charset=utf-8");
    response->body() = "not found: the live view is at /, its updates at /ws\n";
  }
  response->prepare_payload();
  http::async_write(stream_, *response,
                    [self = shared_from_this(), response](beast::error_code error, size_t) {
                      if (!error && response->keep_alive()) {
                        self->read();
                      } else {
                        beast::error_code ignored;
                        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
                      }
                    });
}

WebSocketClient::WebSocketClient(tcp::socket socket, ServerContext& context)
    : socket_(std::move(socket)), context_(context) {}

void WebSocketClient::start(http::request<http::string_body> request) {
  upgrade_ = std::move(request);
  foxglove_ = offers_foxglove(upgrade_);
  socket_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  socket_.read_message_max(kMaxClientMessageBytes);
  const bool foxglove = foxglove_;
  socket_.set_option(
      websocket::stream_base::decorator([foxglove](websocket::response_type& response) {
        response.set(http::field::server, "monocle");
        if (foxglove) response.set(http::field::sec_websocket_protocol, kFoxgloveSubprotocol);
      }));
  socket_.async_accept(
      upgrade_, [self = shared_from_this()](beast::error_code error) { self->on_accept(error); });
}

void WebSocketClient::on_accept(beast::error_code error) {
  if (error) return;
  open_ = true;
  ++context_.clients_now;
  ++context_.clients_total;
  context_.clients.push_back(weak_from_this());
  if (foxglove_) ++context_.foxglove_clients;
  if (foxglove_) {
    outbox_.push({text(foxglove_server_info(context_.session_id)), false});
    outbox_.push({text(foxglove_advertise()), false});
  } else {
    outbox_.push({std::make_shared<const std::string>(context_.hello), false});
  }
  write_next();
  read();
}

void WebSocketClient::read() {
  socket_.async_read(read_buffer_, [self = shared_from_this()](beast::error_code error, size_t) {
    self->on_read(error);
  });
}

void WebSocketClient::on_read(beast::error_code error) {
  if (error) {
    close();
    return;
  }
  if (foxglove_ && socket_.got_text()) {
    on_foxglove_request(beast::buffers_to_string(read_buffer_.data()));
  }
  read_buffer_.consume(read_buffer_.size());
  read();
}

// subscribe / unsubscribe; anything else (the protocol's optional parts:
// parameters, services, client publishing) is not offered in serverInfo's
// capabilities and is ignored.
void WebSocketClient::on_foxglove_request(const std::string& request_text) {
  const nlohmann::json request = nlohmann::json::parse(request_text, nullptr, false);
  if (!request.is_object() || !request.contains("op")) return;
  const std::string op = request.value("op", "");
  if (op == "subscribe" && request.contains("subscriptions") &&
      request["subscriptions"].is_array()) {
    for (const nlohmann::json& subscription : request["subscriptions"]) {
      if (!subscription.is_object() || !subscription.contains("id") ||
          !subscription.contains("channelId"))
        continue;
      const auto channel = subscription["channelId"].get<uint32_t>();
      if (channel < 1 || channel > 3) continue;  // the advertised channels
      subscriptions_[subscription["id"].get<uint32_t>()] = static_cast<FoxgloveChannel>(channel);
    }
  } else if (op == "unsubscribe" && request.contains("subscriptionIds") &&
             request["subscriptionIds"].is_array()) {
    for (const nlohmann::json& id : request["subscriptionIds"]) {
      if (id.is_number_unsigned()) subscriptions_.erase(id.get<uint32_t>());
    }
  }
}

void WebSocketClient::deliver(const LiveUpdate& update) {
  if (!open_) return;
  const uint64_t dropped_before = outbox_.dropped();
  const bool picture = update.kind == LiveUpdate::Kind::picture;
  if (!foxglove_) {
    if (picture) {
      outbox_.set_picture({update.jpeg, true});
    } else if (update.kind == LiveUpdate::Kind::page_batch) {
      outbox_.push({update.json, false, update.updates});
    }
  } else if (update.kind != LiveUpdate::Kind::page_batch) {
    const FoxgloveChannel wanted = picture ? FoxgloveChannel::image
                                   : update.kind == LiveUpdate::Kind::decision
                                       ? FoxgloveChannel::decision
                                       : FoxgloveChannel::messages;
    for (const auto& [subscription, channel] : subscriptions_) {
      if (channel != wanted || (picture && update.foxglove_image == nullptr)) continue;
      const std::string& payload = picture ? *update.foxglove_image : *update.json;
      OutboxItem item{std::make_shared<const std::string>(
                          foxglove_message_data(subscription, update.timestamp_ns, payload)),
                      true};
      if (picture) {
        outbox_.set_picture(std::move(item));
      } else {
        outbox_.push(std::move(item));
      }
    }
  }
  context_.dropped += outbox_.dropped() - dropped_before;
  write_next();
}

void WebSocketClient::write_next() {
  if (writing_ || !open_) return;
  std::optional<OutboxItem> item = outbox_.next();
  if (!item.has_value()) return;
  writing_item_ = std::move(*item);
  writing_ = true;
  socket_.binary(writing_item_.binary);
  socket_.async_write(boost::asio::buffer(*writing_item_.data),
                      [self = shared_from_this()](beast::error_code error, size_t) {
                        self->writing_ = false;
                        self->writing_item_ = {};
                        if (error) {
                          self->close();
                          return;
                        }
                        self->write_next();
                      });
}

void WebSocketClient::close() {
  if (!open_) return;
  open_ = false;
  --context_.clients_now;
  if (foxglove_) --context_.foxglove_clients;
  // What it still had waiting is lost with it.
  context_.dropped += outbox_.pending();
}

}  // namespace monocle::live_detail
