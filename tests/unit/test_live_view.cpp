// The live view's parts (core/live): where --serve listens, a client's
// bounded outbox, the Foxglove framing, and the server itself with a client
// that never reads: the pipeline's offers still all return, and what the
// client did not get is counted.
#include "monocle/base/diagnostics.hpp"
#include "monocle/live/live_json.hpp"
#include "monocle/live/live_server.hpp"
#include "monocle/live/outbox.hpp"
#include "monocle/live/serve_address.hpp"

#include <gtest/gtest.h>
#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

#include <stdexcept>
#include <string>

namespace monocle {
namespace {

TEST(ServeAddress, APortAloneIsTheLoopback) {
  const ServeAddress address = parse_serve_address("8080");
  EXPECT_EQ(address.host, "127.0.0.1");
  EXPECT_EQ(address.port, 8080);
}

TEST(ServeAddress, TakesAHostAnIpv6HostAndLocalhost) {
  EXPECT_EQ(parse_serve_address("0.0.0.0:80").host, "0.0.0.0");
  EXPECT_EQ(parse_serve_address("[::1]:9").host, "::1");
  EXPECT_EQ(parse_serve_address("[::1]:9").port, 9);
  EXPECT_EQ(parse_serve_address("localhost:5").host, "127.0.0.1");
}

TEST(ServeAddress, RefusesWhatIsNotAnAddress) {
  for (const char* bad : {"", "x", "70000", "example.org:80", ":80", "127.0.0.1:", "1.2.3.4:-1"}) {
    EXPECT_THROW(parse_serve_address(bad), std::invalid_argument) << bad;
  }
}

// The shared port parser (base/port_number.hpp) with port 0 admitted, and
// the text a user sees for a port it refuses.
TEST(ServeAddress, PortZeroIsAnyFreePortAndABadPortSaysTheRange) {
  EXPECT_EQ(parse_serve_address("0").port, 0);
  EXPECT_EQ(parse_serve_address("127.0.0.1:65535").port, 65535);
  for (const char* bad : {"70000", "127.0.0.1:", "1.2.3.4:-1", "127.0.0.1:8o", "+80"}) {
    try {
      (void)parse_serve_address(bad);
      ADD_FAILURE() << bad << " was taken";
    } catch (const std::invalid_argument& error) {
      EXPECT_EQ(std::string(error.what()), std::string("'") + bad +
                                               "': the port must be a number from 0 to 65535 (0: "
                                               "any free port)");
    }
  }
}

OutboxItem item(const std::string& text) {
  return {std::make_shared<const std::string>(text), false};
}

TEST(Outbox, LetsTheOldestMessageGoWhenFullAndCountsIt) {
  Outbox outbox(2);
  outbox.push(item("a"));
  outbox.push(item("b"));
  outbox.push(item("c"));
  EXPECT_EQ(outbox.dropped(), 1U);
  EXPECT_EQ(*outbox.next()->data, "b");
  EXPECT_EQ(*outbox.next()->data, "c");
  EXPECT_FALSE(outbox.next().has_value());
}

TEST(Outbox, KeepsOnlyTheLatestPictureAfterTheMessages) {
  Outbox outbox(4);
  outbox.set_picture(item("old picture"));
  outbox.set_picture(item("new picture"));
  outbox.push(item("decision"));
  EXPECT_EQ(outbox.dropped(), 1U);
  EXPECT_EQ(outbox.pending(), 2U);
  EXPECT_EQ(*outbox.next()->data, "decision");
  EXPECT_EQ(*outbox.next()->data, "new picture");
  EXPECT_EQ(outbox.pending(), 0U);
}

TEST(FoxgloveFraming, MessageDataIsOpcodeSubscriptionTimestampPayload) {
  const std::string frame = foxglove_message_data(0x01020304U, 0x1122334455667788ULL, "{}");
  const std::string expected("\x01\x04\x03\x02\x01\x88\x77\x66\x55\x44\x33\x22\x11{}", 15);
  EXPECT_EQ(frame, expected);
}

TEST(FoxgloveFraming, AdvertisesTheDecisionAndImageChannels) {
  const nlohmann::json advertise = foxglove_advertise();
  ASSERT_EQ(advertise["op"], "advertise");
  std::vector<std::string> topics;
  for (const nlohmann::json& channel : advertise["channels"]) {
    topics.push_back(channel["topic"]);
    EXPECT_EQ(channel["encoding"], "json");
    EXPECT_TRUE(nlohmann::json::parse(channel["schema"].get<std::string>()).is_object());
  }
  EXPECT_NE(std::find(topics.begin(), topics.end(), "/monocle/decision"), topics.end());
  EXPECT_NE(std::find(topics.begin(), topics.end(), "/monocle/image"), topics.end());
}

TEST(Base64, MatchesTheRfc4648Vectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
}

uint16_t port_of(const std::string& url) {
  return static_cast<uint16_t>(std::stoi(url.substr(url.rfind(':') + 1)));
}

TEST(LiveServer, APortInUseIsABadInputNamingTheFlag) {
  const LiveServer first(parse_serve_address("0"), "test", {"a"}, 30.0);
  try {
    const LiveServer second(parse_serve_address(std::to_string(port_of(first.url()))), "test",
                            {"a"}, 30.0);
    FAIL() << "a second server listened on the same port";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("--serve"), std::string::npos) << error.what();
  }
}

TEST(LiveServer, AClientThatNeverReadsLosesUpdatesAndHoldsNothingUp) {
  namespace beast = boost::beast;
  namespace net = boost::asio;
  LiveServer server(parse_serve_address("0"), "test", {"a"}, 30.0);

  // A WebSocket client that completes the handshake and then reads nothing.
  net::io_context io;
  beast::websocket::stream<net::ip::tcp::socket> client(io);
  client.next_layer().connect({net::ip::make_address("127.0.0.1"), port_of(server.url())});
  client.handshake("127.0.0.1", "/ws");
  // The page's first update: the server counts the client before sending it.
  beast::flat_buffer hello;
  client.read(hello);
  EXPECT_NE(beast::buffers_to_string(hello.data()).find("\"hello\""), std::string::npos);

  FrameRecord record;
  record.decision.obstacle = false;
  const cv::Mat image(480, 640, CV_8UC3, cv::Scalar(40, 80, 120));
  // Tens of megabytes of updates: more than the sockets' buffers and the
  // outbox hold. Every offer returns although nothing is read.
  for (uint64_t frame = 0; frame < 100000; ++frame) {
    record.frame = frame;
    record.t = static_cast<double>(frame) / 30.0;
    server.offer(image, record);
  }
  const LiveServerStats stats = server.stats();
  EXPECT_EQ(stats.clients, 1U);
  EXPECT_GT(stats.dropped, 0U);
}

}  // namespace
}  // namespace monocle
