// `monocle run --serve`: the live view. An HTTP server on its own thread
// (Boost.Beast) serves one page (embedded in the binary) and, on the same
// port, WebSockets: the page's own updates (decisions, the message space and
// the counters as JSON, the overlay picture as JPEG) and the Foxglove
// WebSocket protocol (subprotocol foxglove.websocket.v1) for Foxglove.
//
// The pipeline only hands over: offer() copies the frame's picture into a
// slot (latest wins, at most kMaxPicturesPerSecond, and only while a client
// is connected) and queues the decision; a worker thread draws the overlay
// (view/overlay.hpp, the same drawing as --overlay), encodes the JPEG and
// builds the JSON; each client has a bounded outbox (outbox.hpp). A slow or
// vanished client loses updates, counted, and never slows the run.
#ifndef MONOCLE_LIVE_LIVE_SERVER_HPP
#define MONOCLE_LIVE_LIVE_SERVER_HPP

#include "monocle/decide/decision.hpp"
#include "monocle/live/serve_address.hpp"
#include "monocle/messages/message_space.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace monocle {

struct LiveServerStats {
  uint64_t clients = 0;   // connections over the run (pages and Foxglove)
  uint64_t pictures = 0;  // overlay pictures encoded
  uint64_t dropped = 0;   // updates not delivered: replaced or let go in a client's outbox
};

class LiveServer {
 public:
  static constexpr double kMaxPicturesPerSecond = 15.0;

  // [host-main] Listens at once; throws InputError naming --serve when the
  // address cannot be bound (in use, not this machine's).
  LiveServer(const ServeAddress& address, const std::string& source,
             const std::vector<std::string>& agent_ids, double fps);
  LiveServer(const LiveServer&) = delete;
  LiveServer& operator=(const LiveServer&) = delete;
  LiveServer(LiveServer&&) = delete;
  LiveServer& operator=(LiveServer&&) = delete;
  ~LiveServer();  // closes every connection and joins its threads

  // The page's address, with the port actually bound (port 0 picks one).
  [[nodiscard]] std::string url() const;

  // [host-main] This frame's picture (read here, not kept) and decision.
  // Returns at once: copies at most one picture per 1/kMaxPicturesPerSecond.
  void offer(const cv::Mat& image, const FrameRecord& record);
  // The message space's messages, for the page's scrolling list.
  [[nodiscard]] std::shared_ptr<MessageSink> message_sink();

  [[nodiscard]] LiveServerStats stats() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace monocle

#endif
