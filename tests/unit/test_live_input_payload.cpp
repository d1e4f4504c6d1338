// What a live --imu / --odometry accepts (inputs/): the addresses that make
// an input live (anything else stays a CSV file) and the JSON payloads, each
// malformed kind refused with a reason. tests/live_inputs.sh runs the real
// transports.
#include <monocle/inputs/live_input_address.hpp>
#include <monocle/inputs/payload.hpp>

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace {

using monocle::LiveInputAddress;
using monocle::parse_live_input_address;

std::string address_error(const std::string& text) {
  try {
    (void)parse_live_input_address(text);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

template <class Parsed>
std::string refusal(const Parsed& parsed) {
  const std::string* reason = std::get_if<std::string>(&parsed);
  return reason != nullptr ? *reason : std::string();
}

TEST(LiveInputAddress, AFileStaysAFile) {
  EXPECT_FALSE(parse_live_input_address("tests/data/sample/imu.csv").has_value());
  EXPECT_FALSE(parse_live_input_address("imu.csv").has_value());
  EXPECT_FALSE(parse_live_input_address("/tmp/mqtt:/x.csv").has_value());
}

TEST(LiveInputAddress, ReadsAnMqttTopic) {
  const std::optional<LiveInputAddress> address =
      parse_live_input_address("mqtt://127.0.0.1:1884/robot/imu");
  ASSERT_TRUE(address.has_value());
  const auto& url = std::get<monocle::MqttUrl>(address->where);
  EXPECT_EQ(url.port, 1884);
  EXPECT_EQ(url.topic, "robot/imu");
  EXPECT_EQ(address->text(), "mqtt://127.0.0.1:1884/robot/imu");
  EXPECT_EQ(std::get<monocle::MqttUrl>(parse_live_input_address("mqtt://broker/imu")->where).port,
            1883);
}

TEST(LiveInputAddress, ReadsAUdpPortOnLoopbackUnlessAHostIsGiven) {
  const auto port_only =
      std::get<monocle::UdpAddress>(parse_live_input_address("udp://9000")->where);
  EXPECT_EQ(port_only.host, "127.0.0.1");
  EXPECT_EQ(port_only.port, 9000);
  const std::optional<LiveInputAddress> any = parse_live_input_address("udp://0.0.0.0:9001");
  EXPECT_EQ(std::get<monocle::UdpAddress>(any->where).host, "0.0.0.0");
  EXPECT_EQ(any->text(), "udp://0.0.0.0:9001");
  const std::optional<LiveInputAddress> v6 = parse_live_input_address("udp://[::1]:9002");
  EXPECT_EQ(std::get<monocle::UdpAddress>(v6->where).host, "::1");
  EXPECT_EQ(v6->text(), "udp://[::1]:9002");
}

TEST(LiveInputAddress, RefusesBadAddressesSayingWhy) {
  EXPECT_NE(address_error("mqtt://127.0.0.1:1883").find("no topic"), std::string::npos);
  EXPECT_NE(address_error("mqtt://127.0.0.1:1883/").find("no topic"), std::string::npos);
  EXPECT_NE(address_error("mqtt://127.0.0.1:0/imu").find("1..65535"), std::string::npos);
  EXPECT_NE(address_error("mqtt://127.0.0.1:1883/imu/#").find("wildcard"), std::string::npos);
  EXPECT_NE(address_error("udp://70000").find("1..65535"), std::string::npos);
  EXPECT_NE(address_error("udp://").find("1..65535"), std::string::npos);
  EXPECT_NE(address_error("udp://host:").find("1..65535"), std::string::npos);
  EXPECT_NE(address_error("udp://:9000").find("host"), std::string::npos);
  EXPECT_NE(address_error("udp://127.0.0.1:9000/imu").find("no path"), std::string::npos);
  EXPECT_NE(address_error("udp://[::1]9000").find("IPv6"), std::string::npos);
}

TEST(OrientationPayload, ReadsPitchRollAndTheSendersTime) {
  const auto parsed =
      monocle::parse_orientation_payload(R"({"t": 12.5, "pitch_deg": -20.25, "roll_deg": 1.5})");
  ASSERT_EQ(refusal(parsed), "");
  const auto& sample = std::get<monocle::Sample<monocle::Orientation>>(parsed);
  EXPECT_DOUBLE_EQ(sample.t, 12.5);
  EXPECT_FLOAT_EQ(sample.value.pitch_deg, -20.25F);
  EXPECT_FLOAT_EQ(sample.value.roll_deg, 1.5F);
}

TEST(OrientationPayload, RollIsOptional) {
  const auto parsed = monocle::parse_orientation_payload(R"({"t": 0, "pitch_deg": -90})");
  ASSERT_EQ(refusal(parsed), "");
  EXPECT_FLOAT_EQ(std::get<monocle::Sample<monocle::Orientation>>(parsed).value.roll_deg, 0.0F);
}

TEST(OrientationPayload, RefusesMalformedPayloadsSayingWhy) {
  using monocle::parse_orientation_payload;
  EXPECT_EQ(refusal(parse_orientation_payload("not json")), "not JSON");
  EXPECT_EQ(refusal(parse_orientation_payload("")), "not JSON");
  EXPECT_EQ(refusal(parse_orientation_payload("[1, 2]")), "not a JSON object");
  EXPECT_EQ(refusal(parse_orientation_payload(R"({"pitch_deg": 1})")), R"(no "t")");
  EXPECT_EQ(refusal(parse_orientation_payload(R"({"t": 1})")), R"(no "pitch_deg")");
  EXPECT_EQ(refusal(parse_orientation_payload(R"({"t": 1, "pitch_deg": "-5"})")),
            R"("pitch_deg" is not a number)");
  EXPECT_NE(refusal(parse_orientation_payload(R"({"t": 1, "pitch_deg": 90.5})")).find("outside"),
            std::string::npos);
  EXPECT_NE(refusal(parse_orientation_payload(R"({"t": 1, "pitch_deg": -91})")).find("outside"),
            std::string::npos);
  EXPECT_NE(refusal(parse_orientation_payload(R"({"t": 1, "pitch_deg": 0, "roll_deg": 1e400})")),
            "");
  EXPECT_NE(refusal(parse_orientation_payload(R"({"t": 1, "pitch_deg": 0, "roll_deg": 181})")), "");
  // JSON has no NaN; a payload with one is not JSON.
  EXPECT_EQ(refusal(parse_orientation_payload(R"({"t": 1, "pitch_deg": NaN})")), "not JSON");
}

TEST(SpeedPayload, ReadsTheSpeedAndRefusesWhatIsNot) {
  using monocle::parse_speed_payload;
  const auto parsed = parse_speed_payload(R"({"t": 3.0, "speed_mps": 0.75})");
  ASSERT_EQ(refusal(parsed), "");
  EXPECT_DOUBLE_EQ(std::get<monocle::Sample<double>>(parsed).value, 0.75);
  EXPECT_EQ(refusal(parse_speed_payload(R"({"t": 3.0})")), R"(no "speed_mps")");
  EXPECT_EQ(refusal(parse_speed_payload(R"({"speed_mps": 1})")), R"(no "t")");
  EXPECT_EQ(refusal(parse_speed_payload(R"({"t": 3.0, "speed_mps": null})")), R"(no "speed_mps")");
  EXPECT_NE(refusal(parse_speed_payload(R"({"t": 3.0, "speed_mps": 150})")).find("outside"),
            std::string::npos);
  EXPECT_EQ(refusal(parse_speed_payload(R"({"t": 3.0, "speed_mps": true})")),
            R"("speed_mps" is not a number)");
}

}  // namespace
