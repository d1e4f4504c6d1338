#include "mqtt_subscriber.hpp"

#include <monocle/base/reconnect_backoff.hpp>

#include <mqtt/async_client.h>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace monocle {
namespace {

using std::chrono::milliseconds;

// As core/publish: retries from a quarter second, doubling up to two.
constexpr std::chrono::seconds kConnectTimeout{2};
// A broker that goes silent without closing the connection is noticed
// after about 1.5 times this; the input goes unknown sooner, by its timeout.
constexpr std::chrono::seconds kKeepAlive{5};
// Samples are superseded by the next: at most once is enough, and a lost
// one costs nothing a newer one does not repair.
constexpr int kQos = 0;

class MqttSubscriber final : public LiveReceiver {
 public:
  MqttSubscriber(const MqttUrl& url, std::string name, const std::string& client_id,
                 PayloadHandler handler)
      : url_(url),
        name_(std::move(name)),
        handler_(std::move(handler)),
        client_(url.server_uri(), client_id) {
    options_.set_clean_session(true);
    options_.set_keep_alive_interval(kKeepAlive);
    options_.set_connect_timeout(kConnectTimeout);
    options_.set_automatic_reconnect(false);  // the thread below reconnects
    client_.set_message_callback([this](const mqtt::const_message_ptr& message) {
      handler_(message->get_payload_str(), SteadyClock::now());
    });
    client_.set_connection_lost_handler([this](const std::string&) { wake_.notify_all(); });
    thread_ = std::thread([this] { stay_subscribed(); });
  }
  MqttSubscriber(const MqttSubscriber&) = delete;
  MqttSubscriber& operator=(const MqttSubscriber&) = delete;
  MqttSubscriber(MqttSubscriber&&) = delete;
  MqttSubscriber& operator=(MqttSubscriber&&) = delete;

  ~MqttSubscriber() override {
    {
      const std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    thread_.join();
    // The client, declared after the handler, is destroyed first: no message
    // reaches the handler after it.
    try {
      if (client_.is_connected()) (void)client_.disconnect()->wait_for(milliseconds(500));
    } catch (const mqtt::exception&) {  // gone anyway
    }
  }

 private:
  // Waits `delay`, less when stopping or when the connection is lost.
  bool pause(milliseconds delay) {
    std::unique_lock lock(mutex_);
    wake_.wait_for(lock, delay, [this] { return stopping_; });
    return !stopping_;
  }

  // Connected and subscribed, or neither: a connection whose subscription
  // failed would otherwise be kept with nothing coming in.
  bool connect_and_subscribe() {
    try {
      if (!client_.connect(options_)->wait_for(kConnectTimeout + std::chrono::seconds(1))) {
        return false;
      }
      if (client_.subscribe(url_.topic, kQos)->wait_for(kConnectTimeout) &&
          client_.is_connected()) {
        return true;
      }
      last_error_ = "the subscription was not acknowledged";
    } catch (const mqtt::exception& error) {
      last_error_ = error.what();
    }
    try {
      if (client_.is_connected()) (void)client_.disconnect()->wait_for(milliseconds(500));
    } catch (const mqtt::exception&) {  // then it is not connected either
    }
    return false;
  }

  void stay_subscribed() {
    ReconnectBackoff retry;
    bool connected = false;
    bool warned = false;  // once per outage
    uint64_t connections = 0;
    while (true) {
      if (client_.is_connected()) {
        if (!pause(milliseconds(200))) return;
        continue;
      }
      if (connected) {
        connected = false;
        spdlog::warn("{}: lost the connection to the broker; reconnecting", name_);
        warned = true;
      }
      if (connect_and_subscribe()) {
        connected = true;
        retry.reset();
        ++connections;
        if (connections == 1 && !warned) {
          spdlog::info("{}: subscribed", name_);
        } else {
          spdlog::warn("{}: subscribed again", name_);
        }
        warned = false;
        continue;
      }
      if (!warned) {
        spdlog::warn(
            "{}: cannot reach the MQTT broker ({}); the run goes on with the input unknown and "
            "subscribes once the broker answers",
            name_, last_error_.empty() ? "no answer" : last_error_);
        warned = true;
      }
      if (!pause(retry.delay())) return;
      retry.failed();
    }
  }

  MqttUrl url_;
  std::string name_;
  PayloadHandler handler_;
  mqtt::async_client client_;
  mqtt::connect_options options_;
  std::string last_error_;  // the thread's own
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;  // guarded by mutex_
  std::thread thread_;
};

}  // namespace

std::unique_ptr<LiveReceiver> make_mqtt_subscriber(const MqttUrl& url, std::string name,
                                                   const std::string& client_id,
                                                   PayloadHandler handler) {
  return std::make_unique<MqttSubscriber>(url, std::move(name), client_id, std::move(handler));
}

}  // namespace monocle
