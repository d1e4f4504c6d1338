// The live view's connections, all on the server's one I/O thread: an HTTP
// connection serves the page or hands its socket to a WebSocket client,
// which speaks either the page's own updates or the Foxglove protocol.
#ifndef MONOCLE_LIVE_SRC_LIVE_CONNECTIONS_HPP
#define MONOCLE_LIVE_SRC_LIVE_CONNECTIONS_HPP

#include "monocle/live/live_json.hpp"
#include "monocle/live/outbox.hpp"

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace monocle::live_detail {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = boost::asio::ip::tcp;

// One thing to show, handed to every client (shared, never copied per page).
// Foxglove clients get decisions and messages one by one, in Message Data
// frames; a page gets them batched, one WebSocket message per worker round
// (a JSON array), which saves a write per update.
struct LiveUpdate {
  enum class Kind { decision, message, page_batch, picture };
  Kind kind = Kind::decision;
  std::shared_ptr<const std::string> json;            // decision, message, page_batch
  std::shared_ptr<const std::string> jpeg;            // picture
  std::shared_ptr<const std::string> foxglove_image;  // picture: foxglove.CompressedImage JSON
  uint64_t timestamp_ns = 0;
  uint64_t updates = 1;  // page_batch: how many it holds
};

class WebSocketClient;

// What the connections share; outlives them (the server's state holds it
// beyond its I/O context).
struct ServerContext {
  std::string hello;       // the page's first update
  std::string session_id;  // Foxglove's serverInfo.sessionId
  std::atomic<uint64_t> clients_total{0};
  std::atomic<uint64_t> clients_now{0};
  std::atomic<uint64_t> dropped{0};
  // Foxglove clients connected now: the picture's base64 JSON is made only
  // for them.
  std::atomic<uint64_t> foxglove_clients{0};
  std::vector<std::weak_ptr<WebSocketClient>> clients;  // I/O thread only
};

// Hands `updates` to every open client; forgets closed ones. I/O thread.
void broadcast(ServerContext& context, const std::vector<LiveUpdate>& updates);

class HttpConnection : public std::enable_shared_from_this<HttpConnection> {
 public:
  HttpConnection(tcp::socket socket, ServerContext& context);
  void start();

 private:
  void read();
  void on_read(beast::error_code error);
  void respond();

  beast::tcp_stream stream_;
  ServerContext& context_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
};

class WebSocketClient : public std::enable_shared_from_this<WebSocketClient> {
 public:
  // Messages a client may have waiting before the oldest is let go.
  static constexpr size_t kOutboxMessages = 64;

  WebSocketClient(tcp::socket socket, ServerContext& context);
  void start(http::request<http::string_body> request);
  void deliver(const LiveUpdate& update);

 private:
  void on_accept(beast::error_code error);
  void read();
  void on_read(beast::error_code error);
  void on_foxglove_request(const std::string& text);
  void write_next();
  void close();

  websocket::stream<beast::tcp_stream> socket_;
  ServerContext& context_;
  http::request<http::string_body> upgrade_;
  bool foxglove_ = false;
  bool open_ = false;
  bool writing_ = false;
  Outbox outbox_{kOutboxMessages};
  OutboxItem writing_item_;
  beast::flat_buffer read_buffer_;
  std::map<uint32_t, FoxgloveChannel> subscriptions_;  // subscription id -> channel
};

}  // namespace monocle::live_detail

#endif
