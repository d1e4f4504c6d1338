// What --publish sends, without a broker (publish/): the address it parses,
// the topics and payloads of one frame, the status, the config digest, and
// the bounded queue that keeps a vanished broker from stalling the run.
// tests/mqtt_publish.sh runs all of it against a real mosquitto.
#include <monocle/base/mqtt_url.hpp>
#include <monocle/messages/message_sinks.hpp>
#include <monocle/publish/config_digest.hpp>
#include <monocle/publish/outgoing_queue.hpp>
#include <monocle/publish/topics.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <string>

namespace {

using monocle::Outgoing;
using monocle::OutgoingQueue;
using monocle::parse_mqtt_url;

std::string error_of(const std::string& url) {
  try {
    (void)parse_mqtt_url(url);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(MqttUrl, ReadsHostPortAndTopic) {
  const monocle::MqttUrl url = parse_mqtt_url("mqtt://127.0.0.1:18830/fleet/robot1");
  EXPECT_EQ(url.host, "127.0.0.1");
  EXPECT_EQ(url.port, 18830);
  EXPECT_EQ(url.topic, "fleet/robot1");
  EXPECT_EQ(url.server_uri(), "tcp://127.0.0.1:18830");
  EXPECT_EQ(url.text(), "mqtt://127.0.0.1:18830/fleet/robot1");
}

TEST(MqttUrl, PortDefaultsToMqttsOwnAndIpv6HostsAreBracketed) {
  EXPECT_EQ(parse_mqtt_url("mqtt://broker.local/robot").port, 1883);
  const monocle::MqttUrl v6 = parse_mqtt_url("mqtt://[::1]:1884/robot");
  EXPECT_EQ(v6.host, "[::1]");
  EXPECT_EQ(v6.port, 1884);
  EXPECT_EQ(v6.server_uri(), "tcp://[::1]:1884");
}

TEST(MqttUrl, RefusesWhatABrokerCouldNotTakeSayingWhy) {
  EXPECT_NE(error_of("tcp://127.0.0.1:1883/robot").find("mqtt://"), std::string::npos);
  EXPECT_NE(error_of("mqtt://127.0.0.1:1883").find("no topic"), std::string::npos);
  EXPECT_NE(error_of("mqtt://127.0.0.1:1883/").find("no topic"), std::string::npos);
  EXPECT_NE(error_of("mqtt://:1883/robot").find("no host"), std::string::npos);
  EXPECT_NE(error_of("mqtt://host:0/robot").find("1..65535"), std::string::npos);
  EXPECT_NE(error_of("mqtt://host:70000/robot").find("1..65535"), std::string::npos);
  EXPECT_NE(error_of("mqtt://host:12ab/robot").find("1..65535"), std::string::npos);
  EXPECT_NE(error_of("mqtt://host:/robot").find("empty"), std::string::npos);
  EXPECT_NE(error_of("mqtt://host/robot/#").find("wildcard"), std::string::npos);
  EXPECT_NE(error_of("mqtt://host/a/+/b").find("wildcard"), std::string::npos);
  EXPECT_NE(error_of("mqtt://host/a//b").find("empty level"), std::string::npos);
  EXPECT_NE(error_of("mqtt://host/a/").find("empty level"), std::string::npos);
  EXPECT_NE(error_of("mqtt://[::1/robot").find("']'"), std::string::npos);
}

TEST(PublishTopics, TheDecisionIsTheLineAndEachAgentGetsItsReportWithFrameAndTime) {
  const nlohmann::json line = {{"schema", 2},
                               {"frame", 7},
                               {"t", 0.5},
                               {"decision", "clear"},
                               {"agents",
                                {{"optical_flow", {{"ran", true}, {"confidence", 0.8}}},
                                 {"floor_detection", {{"ran", false}, {"confidence", 0.0}}}}}};
  const std::vector<Outgoing> out = monocle::decision_publications("robot", line);
  ASSERT_EQ(out.size(), 3U);
  EXPECT_EQ(out[0].topic, "robot/decision");
  EXPECT_EQ(out[0].payload, line.dump());
  EXPECT_FALSE(out[0].retained);
  for (size_t i = 1; i < out.size(); ++i) {
    const nlohmann::json report = nlohmann::json::parse(out[i].payload);
    const std::string id = out[i].topic.substr(std::string("robot/agents/").size());
    EXPECT_EQ(out[i].topic, "robot/agents/" + id);
    EXPECT_EQ(report["frame"], 7);
    EXPECT_EQ(report["t"], 0.5);
    EXPECT_EQ(report["confidence"], line["agents"][id]["confidence"]);
  }
}

TEST(PublishTopics, MessagesAreAsTheRecordingHasThemAndTheStatusIsRetained) {
  const monocle::Message message{"host", "", MONOCLE_INFORM, "decision", "obstacle=true", 0.9, 3};
  const Outgoing published = monocle::message_publication("robot", message);
  EXPECT_EQ(published.topic, "robot/messages");
  EXPECT_EQ(nlohmann::json::parse(published.payload), monocle::to_json(message));

  const Outgoing status = monocle::status_publication("robot", "running", "fnv1a64:00");
  EXPECT_EQ(status.topic, "robot/status");
  EXPECT_TRUE(status.retained);
  EXPECT_EQ(nlohmann::json::parse(status.payload),
            (nlohmann::json{{"state", "running"}, {"config_digest", "fnv1a64:00"}}));
}

TEST(ConfigDigest, TellsFilesApartAndIsStable) {
  // FNV-1a 64 of the empty text is its offset basis.
  EXPECT_EQ(monocle::digest_of_text(""), "fnv1a64:cbf29ce484222325");
  EXPECT_EQ(monocle::digest_of_text("a"), "fnv1a64:af63dc4c8601ec8c");
  EXPECT_NE(monocle::digest_of_text("host: {}"), monocle::digest_of_text("host: {} "));
  EXPECT_EQ(monocle::config_digest("/nonexistent/ontology.yaml"), "unknown");
  const std::string shipped = monocle::config_digest(MONOCLE_SOURCE_DIR "/config/ontology.yaml");
  EXPECT_EQ(shipped.rfind("fnv1a64:", 0), 0U);
  EXPECT_EQ(shipped.size(), std::string("fnv1a64:").size() + 16);
}

TEST(OutgoingQueue, KeepsOrderAndDropsTheOldestWhenFull) {
  OutgoingQueue queue(3);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(queue.push(Outgoing{"t", std::to_string(i), false}), i < 3);
  }
  EXPECT_EQ(queue.pushed(), 5U);
  EXPECT_EQ(queue.dropped(), 2U);
  EXPECT_EQ(queue.size(), 3U);
  for (const char* expected : {"2", "3", "4"}) {
    const std::optional<Outgoing> next = queue.pop(std::chrono::milliseconds(0));
    ASSERT_TRUE(next.has_value());
    EXPECT_EQ(next->payload, expected);
  }
  EXPECT_FALSE(queue.pop(std::chrono::milliseconds(0)).has_value());
}

TEST(OutgoingQueue, AMessagePutBackGoesFirstUnlessNewerOnesFilledTheRoom) {
  OutgoingQueue queue(2);
  queue.push(Outgoing{"t", "a", false});
  std::optional<Outgoing> taken = queue.pop(std::chrono::milliseconds(0));
  queue.push(Outgoing{"t", "b", false});
  queue.push_front(std::move(*taken));
  EXPECT_EQ(queue.pop(std::chrono::milliseconds(0))->payload, "a");

  queue.push(Outgoing{"t", "c", false});  // b, c: full
  taken = queue.pop(std::chrono::milliseconds(0));
  queue.push(Outgoing{"t", "d", false});  // c, d: full again
  queue.push_front(std::move(*taken));    // b is the oldest: dropped
  EXPECT_EQ(queue.dropped(), 1U);
  EXPECT_EQ(queue.drop_all(), 2U);
  EXPECT_EQ(queue.dropped(), 3U);
  EXPECT_EQ(queue.size(), 0U);
}

TEST(OutgoingQueue, WakeEndsAWaitWithNothingToTake) {
  OutgoingQueue queue(1);
  queue.wake();
  EXPECT_FALSE(queue.pop(std::chrono::seconds(30)).has_value());  // returns at once, woken
  EXPECT_THROW(OutgoingQueue(0), std::invalid_argument);
}

}  // namespace
