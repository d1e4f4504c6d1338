// `monocle run --serve`: the real binary and agents on the bundled sample,
// watched by a page client all along. Serving reads the decisions and never
// changes them; the summary accounts for the client; a bad address is bad
// input naming the flag.
#include "sample_run.hpp"

#include <gtest/gtest.h>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace net = boost::asio;
namespace beast = boost::beast;
using monocle::test::decisions_without_timing;
using monocle::test::HostRun;
using monocle::test::run_sample;
using monocle::test::TempDir;

// A port nobody listens on now (the kernel's pick, released again).
uint16_t free_port() {
  net::io_context io;
  net::ip::tcp::acceptor acceptor(io, {net::ip::make_address("127.0.0.1"), 0});
  return acceptor.local_endpoint().port();
}

// A page client: connects as soon as the server listens and reads every
// update until the run ends; counts what it got.
class PageClient {
 public:
  explicit PageClient(uint16_t port) : thread_([this, port] { watch(port); }) {}
  PageClient(const PageClient&) = delete;
  PageClient& operator=(const PageClient&) = delete;
  PageClient(PageClient&&) = delete;
  PageClient& operator=(PageClient&&) = delete;
  ~PageClient() { finish(); }
  // Waits for the client to have read everything (the server closes the
  // connection when the run ends); gives up connecting if it never could.
  void finish() {
    give_up_ = true;
    if (thread_.joinable()) thread_.join();
  }
  std::atomic<int> texts{0};
  std::atomic<int> pictures{0};

 private:
  void watch(uint16_t port) {
    net::io_context io;
    beast::websocket::stream<net::ip::tcp::socket> socket(io);
    for (;;) {
      if (give_up_) return;
      boost::system::error_code error;
      socket.next_layer().connect({net::ip::make_address("127.0.0.1"), port}, error);
      if (!error) break;
      socket.next_layer().close();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    try {
      socket.handshake("127.0.0.1", "/ws");
      for (;;) {
        beast::flat_buffer buffer;
        socket.read(buffer);
        if (socket.got_text()) {
          ++texts;
        } else {
          ++pictures;
        }
      }
    } catch (const std::exception&) {  // the run ended and closed the connection
    }
  }
  std::atomic<bool> give_up_{false};
  std::thread thread_;
};

TEST(RunServe, DecisionsAreTheSameWithAPageWatching) {
  const TempDir dir;
  // At file speed: --realtime drops frames by the clock, so two paced runs
  // differ anyway. The client connects while the agents are created.
  const HostRun plain = run_sample(dir / "plain.jsonl", {});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;

  const uint16_t port = free_port();
  HostRun served;
  int texts = 0;
  int pictures = 0;
  {
    PageClient client(port);
    served = run_sample(dir / "served.jsonl", {"--serve", "127.0.0.1:" + std::to_string(port),
                                               "--summary", (dir / "summary.json").string()});
    client.finish();
    texts = client.texts;
    pictures = client.pictures;
  }
  ASSERT_EQ(served.exit_code, 0) << served.err;
  EXPECT_NE(served.err.find("live view at http://127.0.0.1:" + std::to_string(port) + "/"),
            std::string::npos)
      << served.err;
  EXPECT_EQ(decisions_without_timing(dir / "served.jsonl"),
            decisions_without_timing(dir / "plain.jsonl"));

  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
  ASSERT_TRUE(summary.contains("live_view")) << summary.dump(2);
  EXPECT_EQ(summary["live_view"]["clients"], 1);
  EXPECT_GT(summary["live_view"]["pictures"].get<int>(), 0);
  EXPECT_GT(texts, 1);  // the hello and decisions
  EXPECT_GT(pictures, 0);
}

TEST(RunServe, ABadAddressIsBadInputNamingTheFlag) {
  const TempDir dir;
  for (const char* bad : {"8080x", "example.org:80", "127.0.0.1:70000"}) {
    const HostRun run = run_sample(dir / "out.jsonl", {"--serve", bad});
    EXPECT_EQ(run.exit_code, 2) << bad << ": " << run.err;
    EXPECT_NE(run.err.find("--serve"), std::string::npos) << run.err;
  }
}

}  // namespace
