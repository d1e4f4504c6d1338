#include "monocle/publish/mqtt_publisher.hpp"

#include "monocle/publish/outgoing_queue.hpp"
#include "monocle/publish/topics.hpp"

#include <monocle/base/reconnect_backoff.hpp>

#include <mqtt/async_client.h>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace monocle {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

// Publications sent and not yet acknowledged, at most: enough to keep a
// link with some latency busy, few enough that a loss forgets little.
constexpr size_t kInFlightWindow = 64;
constexpr std::chrono::seconds kConnectTimeout{2};
// A broker that goes silent without closing the connection is noticed
// after about 1.5 times this.
constexpr std::chrono::seconds kKeepAlive{5};

const char* const kLostStatus = R"({"state":"lost"})";

class MessagesToQueue final : public MessageSink {
 public:
  MessagesToQueue(std::shared_ptr<OutgoingQueue> queue, std::string prefix)
      : queue_(std::move(queue)), prefix_(std::move(prefix)) {}
  void on_message(const Message& message) noexcept override {
    try {
      queue_->push(message_publication(prefix_, message));
    } catch (...) {  // out of memory: the message is not published, the run goes on
    }
  }

 private:
  std::shared_ptr<OutgoingQueue> queue_;
  std::string prefix_;
};

class MqttPublisher final : public DecisionPublisher {
 public:
  explicit MqttPublisher(const MqttPublishOptions& options)
      : options_(options),
        queue_(std::make_shared<OutgoingQueue>(options.queue_capacity)),
        client_(options.url.server_uri(), options.client_id) {
    connect_options_.set_clean_session(true);
    connect_options_.set_keep_alive_interval(kKeepAlive);
    connect_options_.set_connect_timeout(kConnectTimeout);
    connect_options_.set_automatic_reconnect(false);  // the sending thread reconnects
    connect_options_.set_will(mqtt::will_options(options.url.topic + "/status",
                                                 std::string(kLostStatus), options.qos, true));
    client_.set_connection_lost_handler([this](const std::string&) { queue_->wake(); });
    sender_ = std::thread([this] { send_until_stopped(); });
  }
  MqttPublisher(const MqttPublisher&) = delete;
  MqttPublisher& operator=(const MqttPublisher&) = delete;
  MqttPublisher(MqttPublisher&&) = delete;
  MqttPublisher& operator=(MqttPublisher&&) = delete;
  ~MqttPublisher() override {
    if (sender_.joinable()) (void)finish();
  }

  void publish_decision(const nlohmann::json& line) override {
    for (Outgoing& message : decision_publications(options_.url.topic, line)) {
      queue_->push(std::move(message));
    }
  }

  std::shared_ptr<MessageSink> message_sink() override {
    return std::make_shared<MessagesToQueue>(queue_, options_.url.topic);
  }

  PublishAccount finish() override {
    if (sender_.joinable()) {
      {
        const std::lock_guard lock(mutex_);
        stopping_ = true;
        finish_by_ = Clock::now() + options_.finish_timeout;
      }
      stop_.notify_all();
      queue_->wake();
      sender_.join();
    }
    PublishAccount account;
    account.target = options_.url.text();
    account.queued = queue_->pushed();
    account.sent = sent_;
    account.dropped = queue_->dropped() + lost_;
    account.connections = connections_;
    return account;
  }

 private:
  [[nodiscard]] bool stopping() const {
    const std::lock_guard lock(mutex_);
    return stopping_;
  }
  [[nodiscard]] Clock::time_point finish_by() const {
    const std::lock_guard lock(mutex_);
    return finish_by_;
  }

  // Waits `delay`, or less when finish() is called.
  void pause(milliseconds delay) {
    std::unique_lock lock(mutex_);
    stop_.wait_for(lock, delay, [this] { return stopping_; });
  }

  bool connect() {
    try {
      const mqtt::token_ptr token = client_.connect(connect_options_);
      if (!token->wait_for(kConnectTimeout + std::chrono::seconds(1))) return false;
    } catch (const mqtt::exception& error) {
      last_error_ = error.what();
      return false;
    }
    return client_.is_connected();
  }

  void send_status(const std::string& state) {
    const Outgoing status = status_publication(options_.url.topic, state, options_.config_digest);
    try {
      status_token_ = client_.publish(status.topic, status.payload.data(), status.payload.size(),
                                      options_.qos, true);
    } catch (const mqtt::exception& error) {
      spdlog::debug("publish: status '{}' not sent: {}", state, error.what());
    }
  }

  // Counts what the broker acknowledged, from the oldest publication on.
  void settle_in_flight() {
    while (!in_flight_.empty()) {
      try {
        if (!in_flight_.front()->try_wait()) return;
        ++sent_;
      } catch (const mqtt::exception&) {
        ++lost_;
      }
      in_flight_.pop_front();
    }
  }

  // Publications of a connection that is gone: paho forgets them with a
  // clean session, so they count as dropped.
  void forget_in_flight() {
    settle_in_flight();
    lost_ += in_flight_.size();
    in_flight_.clear();
  }

  void wait_for_oldest(milliseconds longest) {
    try {
      (void)in_flight_.front()->wait_for(longest);
    } catch (const mqtt::exception&) {  // counted by settle_in_flight()
    }
  }

  // Connects, with the backoff, until connected or stopping. False when stopping.
  bool reconnect() {
    ReconnectBackoff retry;
    while (!stopping()) {
      if (connect()) {
        ++connections_;
        if (connections_ == 1) {
          spdlog::info("publish: connected to {}", options_.url.text());
        } else {
          spdlog::warn("publish: connected to {} again", options_.url.text());
        }
        warned_ = false;
        send_status("running");
        return true;
      }
      if (!warned_) {
        spdlog::warn(
            "publish: cannot reach the MQTT broker at {} ({}); the run goes on, decisions queue "
            "up (at most {}, the oldest dropped) and are sent once it answers",
            options_.url.text(), last_error_.empty() ? "no answer" : last_error_,
            options_.queue_capacity);
        warned_ = true;
      }
      pause(retry.delay());
      retry.failed();
    }
    return false;
  }

  void send_until_stopped() {
    bool connected = false;
    while (true) {
      settle_in_flight();
      if (!client_.is_connected()) {
        if (connected) {
          connected = false;
          forget_in_flight();
          spdlog::warn("publish: lost the connection to {}; reconnecting, decisions queue up",
                       options_.url.text());
          warned_ = true;  // once per outage
        }
        // A broker away at the end is not waited for.
        if (stopping() || !reconnect()) break;
        connected = true;
        continue;
      }
      const bool ending = stopping();
      if (ending && Clock::now() >= finish_by()) break;
      if (in_flight_.size() >= kInFlightWindow) {
        wait_for_oldest(milliseconds(50));
        continue;
      }
      std::optional<Outgoing> message = queue_->pop(ending ? milliseconds(0) : milliseconds(100));
      if (!message.has_value()) {
        if (ending) break;  // everything queued is sent
        continue;
      }
      try {
        in_flight_.push_back(client_.publish(message->topic, message->payload.data(),
                                             message->payload.size(), options_.qos,
                                             message->retained));
      } catch (const mqtt::exception& error) {
        if (!client_.is_connected()) {
          queue_->push_front(std::move(*message));  // sent after the reconnection
        } else {
          ++lost_;
          spdlog::debug("publish: {} refused: {}", message->topic, error.what());
        }
      }
    }
    end_connection();
  }

  void end_connection() {
    if (client_.is_connected()) {
      send_status("stopped");
      while (!in_flight_.empty() && Clock::now() < finish_by() && client_.is_connected()) {
        wait_for_oldest(milliseconds(50));
        settle_in_flight();
      }
      if (status_token_) {
        try {
          const auto left =
              std::max(milliseconds(100),
                       std::chrono::duration_cast<milliseconds>(finish_by() - Clock::now()));
          (void)status_token_->wait_for(left);
        } catch (const mqtt::exception&) {
        }
      }
    }
    forget_in_flight();
    (void)queue_->drop_all();  // what a broker away at the end never got
    try {
      if (client_.is_connected()) (void)client_.disconnect()->wait_for(std::chrono::seconds(1));
    } catch (const mqtt::exception&) {
    }
  }

  const MqttPublishOptions options_;
  std::shared_ptr<OutgoingQueue> queue_;
  mqtt::async_client client_;
  mqtt::connect_options connect_options_;
  // The sending thread's own, read by finish() after the join.
  std::deque<mqtt::delivery_token_ptr> in_flight_;
  mqtt::delivery_token_ptr status_token_;
  uint64_t sent_ = 0;
  uint64_t lost_ = 0;
  uint64_t connections_ = 0;
  bool warned_ = false;
  std::string last_error_;

  mutable std::mutex mutex_;
  std::condition_variable stop_;
  bool stopping_ = false;
  Clock::time_point finish_by_{};
  std::thread sender_;  // last: started once everything above exists
};

}  // namespace

std::unique_ptr<DecisionPublisher> make_mqtt_publisher(const MqttPublishOptions& options) {
  if (options.qos < 0 || options.qos > 2) {
    throw std::invalid_argument(fmt::format("QoS {} is not 0, 1 or 2", options.qos));
  }
  MqttPublishOptions chosen = options;
  if (chosen.client_id.empty()) chosen.client_id = fmt::format("monocle-{}", ::getpid());
  try {
    return std::make_unique<MqttPublisher>(chosen);
  } catch (const mqtt::exception& error) {
    throw std::invalid_argument(
        fmt::format("the MQTT client refuses {}: {}", chosen.url.text(), error.what()));
  }
}

}  // namespace monocle
