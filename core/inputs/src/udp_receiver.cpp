#include "udp_receiver.hpp"

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

#include <fmt/format.h>

#include <array>
#include <stdexcept>
#include <thread>

namespace monocle {
namespace {

namespace asio = boost::asio;
using asio::ip::udp;

constexpr size_t kLargestDatagram = 65536;

udp::endpoint endpoint_of(asio::io_context& io, const UdpAddress& address) {
  boost::system::error_code error;
  udp::resolver resolver(io);
  const udp::resolver::results_type found =
      resolver.resolve(address.host, std::to_string(address.port),
                       udp::resolver::numeric_service | udp::resolver::passive, error);
  if (error || found.empty()) {
    throw std::runtime_error(
        fmt::format("cannot resolve the host '{}': {}", address.host, error.message()));
  }
  return found.begin()->endpoint();
}

class UdpReceiver final : public LiveReceiver {
 public:
  UdpReceiver(const UdpAddress& address, PayloadHandler handler)
      : handler_(std::move(handler)), socket_(io_) {
    const udp::endpoint endpoint = endpoint_of(io_, address);
    boost::system::error_code error;
    socket_.open(endpoint.protocol(), error);
    if (!error) socket_.bind(endpoint, error);
    if (error) {
      throw std::runtime_error("cannot listen on it: " + error.message());
    }
    receive();
    thread_ = std::thread([this] { io_.run(); });
  }
  UdpReceiver(const UdpReceiver&) = delete;
  UdpReceiver& operator=(const UdpReceiver&) = delete;
  UdpReceiver(UdpReceiver&&) = delete;
  UdpReceiver& operator=(UdpReceiver&&) = delete;

  ~UdpReceiver() override {
    io_.stop();
    thread_.join();
  }

 private:
  void receive() {
    socket_.async_receive(asio::buffer(buffer_),
                          [this](const boost::system::error_code& error, size_t size) {
                            if (error == asio::error::operation_aborted) return;
                            // A failed receive (an ICMP error on some systems) is passed over.
                            if (!error) {
                              handler_(std::string_view(buffer_.data(), size), SteadyClock::now());
                            }
                            receive();
                          });
  }

  PayloadHandler handler_;
  asio::io_context io_;
  udp::socket socket_;
  std::array<char, kLargestDatagram> buffer_{};
  std::thread thread_;
};

}  // namespace

std::unique_ptr<LiveReceiver> make_udp_receiver(const UdpAddress& address, PayloadHandler handler) {
  return std::make_unique<UdpReceiver>(address, std::move(handler));
}

}  // namespace monocle
