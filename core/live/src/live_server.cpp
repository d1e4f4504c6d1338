#include "monocle/live/live_server.hpp"

#include "live_connections.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/view/decision_view.hpp"
#include "monocle/view/overlay.hpp"
#include "monocle/view/picture_files.hpp"

#include <spdlog/spdlog.h>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/address.hpp>
#include <boost/asio/post.hpp>
#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

namespace monocle {
namespace {

namespace net = boost::asio;
using live_detail::LiveUpdate;
using live_detail::ServerContext;
using live_detail::tcp;
using Clock = std::chrono::steady_clock;

// Updates waiting for the worker; bounded like a client's outbox.
constexpr size_t kMaxWaiting = 256;
// Batches handed to the I/O thread and not yet sent out: beyond this the
// I/O thread is behind (many clients, a slow machine) and new ones are let go.
constexpr int kMaxBatchesInFlight = 4;
constexpr int kJpegQuality = 80;

uint64_t wall_clock_ns() {
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::system_clock::now().time_since_epoch())
                                   .count());
}

struct Picture {
  cv::Mat image;
  DecisionView view;
  ConfidenceHistory history;
};

// What the pipeline hands the worker: shared with the message sink, which
// the session may keep beyond the server.
struct Handover {
  std::mutex mutex;
  std::condition_variable ready;
  bool stopping = false;
  std::deque<std::pair<DecisionView, LiveCounters>> decisions;
  std::deque<Message> messages;
  std::optional<Picture> picture;
  std::atomic<bool> anyone_watching{false};
  std::atomic<uint64_t> dropped{0};  // let go before reaching a client's outbox

  template <typename Queue, typename Item>
  void add(Queue& queue, Item item) {
    if (queue.size() >= kMaxWaiting) {
      queue.pop_front();
      ++dropped;
    }
    queue.push_back(std::move(item));
  }
};

class LiveMessageSink final : public MessageSink {
 public:
  explicit LiveMessageSink(std::shared_ptr<Handover> handover) : handover_(std::move(handover)) {}
  void on_message(const Message& message) noexcept override {
    if (!handover_->anyone_watching) return;
    try {
      {
        const std::lock_guard lock(handover_->mutex);
        handover_->add(handover_->messages, message);
      }
      handover_->ready.notify_one();
    } catch (const std::exception&) {
      ++handover_->dropped;  // out of memory: the page misses a message
    }
  }

 private:
  std::shared_ptr<Handover> handover_;
};

}  // namespace

struct LiveServer::State {
  // Declared before the I/O context: the connections it destroys refer to it.
  ServerContext context;
  std::shared_ptr<Handover> handover = std::make_shared<Handover>();
  std::shared_ptr<LiveMessageSink> sink = std::make_shared<LiveMessageSink>(handover);
  double fps = 30.0;
  ConfidenceHistory history{overlay_history_frames(30.0)};  // host-main
  Clock::time_point started = Clock::now();
  std::optional<Clock::time_point> last_picture;
  uint64_t frames = 0;
  uint64_t obstacle_frames = 0;
  std::atomic<uint64_t> pictures{0};
  std::atomic<int> batches_in_flight{0};
  std::string url;

  net::io_context io{1};
  tcp::acceptor acceptor{io};
  std::thread io_thread;
  std::thread worker;

  void accept() {
    acceptor.async_accept([this](boost::system::error_code error, tcp::socket socket) {
      if (!acceptor.is_open()) return;
      if (!error)
        std::make_shared<live_detail::HttpConnection>(std::move(socket), context)->start();
      accept();
    });
  }

  void work();
  std::vector<LiveUpdate> updates_of(std::deque<std::pair<DecisionView, LiveCounters>>& decisions,
                                     std::deque<Message>& messages,
                                     std::optional<Picture>& picture);
};

std::vector<LiveUpdate> LiveServer::State::updates_of(
    std::deque<std::pair<DecisionView, LiveCounters>>& decisions, std::deque<Message>& messages,
    std::optional<Picture>& picture) {
  const uint64_t now_ns = wall_clock_ns();
  const auto dump = [](const nlohmann::json& json) {
    return std::make_shared<const std::string>(
        json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  };
  std::vector<LiveUpdate> updates;
  updates.reserve(messages.size() + decisions.size());
  for (const Message& message : messages) {
    updates.push_back({LiveUpdate::Kind::message, dump(message_update(message)), {}, {}, now_ns});
  }
  for (auto& [view, counters] : decisions) {
    counters.dropped = context.dropped + handover->dropped;
    counters.clients = context.clients_now;
    updates.push_back(
        {LiveUpdate::Kind::decision, dump(decision_update(view, counters)), {}, {}, now_ns});
  }
  if (!updates.empty()) {
    std::string batch = "[";
    for (const LiveUpdate& update : updates) {
      if (batch.size() > 1) batch += ',';
      batch += *update.json;
    }
    batch += ']';
    LiveUpdate page{LiveUpdate::Kind::page_batch,
                    std::make_shared<const std::string>(std::move(batch)),
                    {},
                    {},
                    now_ns};
    page.updates = updates.size();
    updates.push_back(std::move(page));
  }
  if (picture.has_value()) {
    cv::Mat drawn;
    draw_overlay(picture->image, picture->view, picture->history,
                 static_cast<double>(picture->history.capacity()) / fps, drawn);
    std::vector<uchar> encoded;
    if (encode_picture(".jpg", drawn, encoded, {cv::IMWRITE_JPEG_QUALITY, kJpegQuality})) {
      auto jpeg = std::make_shared<const std::string>(encoded.begin(), encoded.end());
      std::shared_ptr<const std::string> foxglove;
      if (context.foxglove_clients > 0) {
        foxglove = std::make_shared<const std::string>(foxglove_compressed_image(*jpeg, now_ns));
      }
      updates.push_back(
          {LiveUpdate::Kind::picture, {}, std::move(jpeg), std::move(foxglove), now_ns});
      ++pictures;
    }
  }
  return updates;
}

void LiveServer::State::work() {
  for (;;) {
    std::deque<std::pair<DecisionView, LiveCounters>> decisions;
    std::deque<Message> messages;
    std::optional<Picture> picture;
    {
      std::unique_lock lock(handover->mutex);
      handover->ready.wait(lock, [&] {
        return handover->stopping || !handover->decisions.empty() || !handover->messages.empty() ||
               handover->picture.has_value();
      });
      if (handover->stopping) return;
      decisions.swap(handover->decisions);
      messages.swap(handover->messages);
      picture.swap(handover->picture);
    }
    try {
      std::vector<LiveUpdate> updates = updates_of(decisions, messages, picture);
      if (batches_in_flight >= kMaxBatchesInFlight) {
        handover->dropped += updates.size();
        continue;
      }
      ++batches_in_flight;
      net::post(io, [this, updates = std::move(updates)] {
        --batches_in_flight;
        live_detail::broadcast(context, updates);
      });
    } catch (const std::exception& error) {
      // A picture that cannot be drawn or encoded is a lost update, not a
      // failed run: the live view is a window on the run, not one of its outputs.
      spdlog::warn("live view: {}", error.what());
      handover->dropped += decisions.size() + messages.size() + (picture.has_value() ? 1 : 0);
    }
  }
}

LiveServer::LiveServer(const ServeAddress& address, const std::string& source,
                       const std::vector<std::string>& agent_ids, double fps)
    : state_(std::make_unique<State>()) {
  State& state = *state_;
  state.fps = fps > 0.0 ? fps : 30.0;
  state.history = ConfidenceHistory(overlay_history_frames(fps));
  state.context.hello = hello_update(source, agent_ids)
                            .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  state.context.session_id = std::to_string(wall_clock_ns());
  const std::string where = address.host + ":" + std::to_string(address.port);
  try {
    const tcp::endpoint endpoint(net::ip::make_address(address.host), address.port);
    state.acceptor.open(endpoint.protocol());
    state.acceptor.set_option(net::socket_base::reuse_address(true));
    state.acceptor.bind(endpoint);
    state.acceptor.listen();
    const tcp::endpoint bound = state.acceptor.local_endpoint();
    const std::string host = bound.address().is_v6() ? "[" + bound.address().to_string() + "]"
                                                     : bound.address().to_string();
    state.url = "http://" + host + ":" + std::to_string(bound.port()) + "/";
  } catch (const boost::system::system_error& error) {
    throw InputError({Diagnostic{"--serve",
                                 {},
                                 "cannot listen on " + where + ": " + error.code().message() +
                                     "; pick another port (0: any free one) or an address of "
                                     "this machine"}});
  }
  state.accept();
  state.io_thread = std::thread([&state] {
    try {
      state.io.run();
    } catch (const std::exception& error) {
      spdlog::warn("live view stopped: {}", error.what());
    }
  });
  state.worker = std::thread([&state] { state.work(); });
}

LiveServer::~LiveServer() {
  State& state = *state_;
  {
    const std::lock_guard lock(state.handover->mutex);
    state.handover->stopping = true;
  }
  state.handover->ready.notify_one();
  state.worker.join();
  net::post(state.io, [&state] {
    boost::system::error_code ignored;
    state.acceptor.close(ignored);
  });
  state.io.stop();
  state.io_thread.join();
}

std::string LiveServer::url() const {
  return state_->url;
}

void LiveServer::offer(const cv::Mat& image, const FrameRecord& record) {
  State& state = *state_;
  const DecisionView view = decision_view_of(record);
  ++state.frames;
  if (view.obstacle) ++state.obstacle_frames;
  // The confidence strip needs every frame, watched or not.
  state.history.add(view);
  const bool watching = state.context.clients_now > 0;
  state.handover->anyone_watching = watching;
  if (!watching) return;

  const Clock::time_point now = Clock::now();
  const double elapsed_s = std::chrono::duration<double>(now - state.started).count();
  const LiveCounters counters{
      state.frames, state.obstacle_frames,
      elapsed_s > 0.0 ? static_cast<double>(state.frames) / elapsed_s : 0.0};
  const bool picture_due = !state.last_picture.has_value() ||
                           std::chrono::duration<double>(now - *state.last_picture).count() >=
                               1.0 / kMaxPicturesPerSecond;
  std::optional<Picture> picture;
  if (picture_due && !image.empty()) {
    picture = Picture{image.clone(), view, state.history};
    state.last_picture = now;
  }
  {
    const std::lock_guard lock(state.handover->mutex);
    state.handover->add(state.handover->decisions, std::make_pair(view, counters));
    // Latest wins: a picture the worker has not taken yet is replaced.
    if (picture.has_value()) state.handover->picture = std::move(picture);
  }
  state.handover->ready.notify_one();
}

std::shared_ptr<MessageSink> LiveServer::message_sink() {
  return state_->sink;
}

LiveServerStats LiveServer::stats() const {
  const State& state = *state_;
  return {state.context.clients_total, state.pictures,
          state.context.dropped + state.handover->dropped};
}

}  // namespace monocle
