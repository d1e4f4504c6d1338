// libmonocle as a program embedding the host uses it: through its one public
// header and the shared library only. Pulled from the bundled sample it
// decides as `monocle run` does; frames pushed by the program are decided as
// the same frames read from the file; bad input is a monocle::host::Error
// with the CLI's text; stop() from another thread ends a run; a live imu on
// a UDP port reaches the decision lines with its age.
#include <monocle/host/host.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace host = monocle::host;

const fs::path kSample = fs::path(MONOCLE_SOURCE_DIR) / "tests/data/sample";

host::Options sample_options() {
  host::Options options;
  options.ontology = (fs::path(MONOCLE_SOURCE_DIR) / "config/ontology.yaml").string();
  options.camera_file = (kSample / "camera.yaml").string();
  return options;
}

host::SourceOptions sample_source() {
  host::SourceOptions source;
  source.source = (kSample / "video.avi").string();
  source.imu = (kSample / "imu.csv").string();
  return source;
}

// A decision line without what depends on the machine's timing.
std::string without_timing(const std::string& line) {
  nlohmann::json json = nlohmann::json::parse(line);
  for (auto& agent : json["agents"]) agent.erase("cpu_ms");
  return json.dump();
}

std::vector<std::string> lines_of(const fs::path& file) {
  std::vector<std::string> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) lines.push_back(without_timing(line));
  return lines;
}

fs::path scratch(const std::string& name) {
  fs::path folder = fs::temp_directory_path() / ("monocle_host_library_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// The struct's fields say what the line says.
void expect_fields_match_line(const host::Decision& decision) {
  const nlohmann::json line = nlohmann::json::parse(decision.json);
  EXPECT_EQ(decision.frame, line["frame"].get<uint64_t>());
  EXPECT_EQ(decision.obstacle, line["obstacle"].get<bool>());
  EXPECT_EQ(decision.known, line["decision"] != "unknown");
  EXPECT_EQ(decision.agent.value_or(""), line["agent"].is_null() ? "" : line["agent"]);
  EXPECT_DOUBLE_EQ(decision.confidence, line["confidence"].get<double>());
  EXPECT_EQ(decision.ttc_s.has_value(), !line["ttc_s"].is_null());
  EXPECT_EQ(decision.distance_m.has_value(), line.contains("distance_m"));
  ASSERT_EQ(decision.agents.size(), line["agents"].size());
  for (const host::AgentResult& agent : decision.agents) {
    const nlohmann::json& entry = line["agents"][agent.id];
    EXPECT_EQ(agent.ran, entry["ran"].get<bool>()) << agent.id;
    EXPECT_DOUBLE_EQ(agent.confidence, entry["confidence"].get<double>()) << agent.id;
    EXPECT_EQ(agent.obstacle.has_value(), !entry["obstacle"].is_null()) << agent.id;
  }
}

TEST(HostLibrary, PulledFromTheSampleDecidesAsMonocleRun) {
  const fs::path folder = scratch("pull");
  const std::string command =
      std::string(MONOCLE_HOST_BINARY) + " run --config " + sample_options().ontology +
      " --source " + sample_source().source + " --imu " + sample_source().imu + " --camera " +
      sample_options().camera_file + " --quiet --out " + (folder / "cli.jsonl").string();
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const std::vector<std::string> expected = lines_of(folder / "cli.jsonl");
  ASSERT_EQ(expected.size(), 150U);

  host::Options options = sample_options();
  uint64_t decision_messages = 0;
  options.on_message = [&](const host::Message& message) {
    if (message.sender == "host" && message.concept_name == "decision") ++decision_messages;
  };
  host::Host embedded(options);
  embedded.open(sample_source());
  std::vector<std::string> got;
  while (const std::optional<host::Decision> decision = embedded.next()) {
    expect_fields_match_line(*decision);
    got.push_back(without_timing(decision->json));
  }
  const host::Summary summary = embedded.finish();
  ASSERT_EQ(got.size(), expected.size());
  for (size_t i = 0; i < got.size(); ++i) ASSERT_EQ(got[i], expected[i]) << "frame " << i;
  EXPECT_EQ(summary.frames, 150U);
  EXPECT_EQ(summary.end_reason, "end of input");
  EXPECT_EQ(summary.agents.size(), embedded.agents().size());
  // Every frame's decision but the last was shown before the next frame; the
  // last one when the run finished.
  EXPECT_EQ(decision_messages, 150U);
  EXPECT_NE(summary.json.find("\"frames\": 150"), std::string::npos) << summary.json;
  // What the command line's summary says of timing, typed.
  EXPECT_EQ(summary.frames_dropped, 0U);
  EXPECT_EQ(summary.frames_skipped, 0U);
  ASSERT_TRUE(summary.first_frame_ms.has_value());
  EXPECT_GT(*summary.first_frame_ms, 0.0);
  ASSERT_TRUE(summary.latency.has_value());
  EXPECT_EQ(summary.latency->decisions, 150U);
  EXPECT_LE(summary.latency->p50_ms, summary.latency->p99_ms);
  EXPECT_LE(summary.latency->steady_p99_ms, summary.latency->max_ms);
  ASSERT_TRUE(summary.frame_period_ms.has_value());
  EXPECT_NEAR(*summary.frame_period_ms, 1000.0 / 15.0, 1e-6);  // the sample's 15 fps
  ASSERT_TRUE(summary.latency_bound_ms.has_value());
  EXPECT_GT(*summary.latency_bound_ms, *summary.frame_period_ms);
}

TEST(HostLibrary, PushedFramesAreDecidedAsTheSameFramesFromTheFile) {
  constexpr uint64_t kFrames = 40;
  constexpr double kPitch = -10.0;
  host::Host embedded(sample_options());
  host::SourceOptions source = sample_source();
  source.imu.clear();
  source.pitch_deg = kPitch;
  source.max_frames = kFrames;
  embedded.open(source);
  std::vector<host::Decision> pulled;
  while (std::optional<host::Decision> decision = embedded.next()) pulled.push_back(*decision);
  embedded.finish();
  ASSERT_EQ(pulled.size(), kFrames);

  cv::VideoCapture video(source.source);
  ASSERT_TRUE(video.isOpened());
  cv::Mat image;
  for (const host::Decision& expected : pulled) {
    ASSERT_TRUE(video.read(image));
    host::Frame frame;
    frame.width = image.cols;
    frame.height = image.rows;
    frame.stride = image.step;
    frame.data = image.data;
    frame.timestamp_s = expected.t;  // the file's own timestamps
    frame.pitch_deg = kPitch;
    const std::optional<host::Decision> decision = embedded.push(frame);
    ASSERT_TRUE(decision.has_value());
    EXPECT_EQ(without_timing(decision->json), without_timing(expected.json));
  }
  EXPECT_EQ(embedded.finish().frames, kFrames);
}

TEST(HostLibrary, AMalformedFrameIsRefusedWithTheFieldNamed) {
  host::Host embedded(sample_options());
  const std::vector<uint8_t> pixels(std::size_t{16} * 16 * 3);
  host::Frame frame;
  frame.width = 16;
  frame.height = 16;
  frame.stride = 16;  // a gray row's length, for BGR pixels
  frame.data = pixels.data();
  try {
    embedded.push(frame);
    FAIL() << "a stride shorter than a row was accepted";
  } catch (const host::Error& error) {
    EXPECT_NE(std::string(error.what()).find("stride"), std::string::npos) << error.what();
  }
}

TEST(HostLibrary, ABadOntologyIsAnErrorNamingTheFile) {
  const fs::path file = scratch("bad") / "broken.yaml";
  std::ofstream(file) << "version: 1\nagents:\n  optical_flow: {nonsense: 3}\n";
  host::Options options;
  options.ontology = file.string();
  try {
    host::Host embedded(options);
    FAIL() << "a bad ontology was accepted";
  } catch (const host::Error& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find(file.string() + ":3:"), std::string::npos) << text;
    EXPECT_NE(text.find("error:"), std::string::npos) << text;
  }
  options.ontology = "/nonexistent/ontology.yaml";
  EXPECT_THROW(host::Host{options}, host::Error);
}

TEST(HostLibrary, StopFromAnotherThreadEndsTheRun) {
  host::Host embedded(sample_options());
  host::SourceOptions source = sample_source();
  source.realtime = true;  // paced at the file's 15 fps: 10 s for the whole clip
  embedded.open(source);
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(800));
    embedded.stop();
  });
  const auto start = std::chrono::steady_clock::now();
  uint64_t frames = 0;
  while (embedded.next().has_value()) ++frames;
  const auto took = std::chrono::steady_clock::now() - start;
  stopper.join();
  const host::Summary summary = embedded.finish();
  EXPECT_EQ(summary.end_reason, "interrupted");
  EXPECT_LT(frames, 150U);
  EXPECT_LT(took, std::chrono::seconds(5));
  // A stopped host opens a new run.
  source.realtime = false;
  source.max_frames = 3;
  embedded.open(source);
  while (embedded.next().has_value()) {
  }
  EXPECT_EQ(embedded.finish().frames, 3U);
}

// A UDP port on the loopback that was free a moment ago, and a sender of
// pitch samples to it every 20 ms until stopped.
class UdpPitchSender {
 public:
  UdpPitchSender() : socket_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t size = sizeof(address);
    const int probe = ::socket(AF_INET, SOCK_DGRAM, 0);
    (void)::bind(probe, reinterpret_cast<sockaddr*>(&address), size);
    (void)::getsockname(probe, reinterpret_cast<sockaddr*>(&address), &size);
    ::close(probe);
    port_ = ntohs(address.sin_port);
    thread_ = std::thread([this, address] {
      for (int i = 0; !stop_.load(); ++i) {
        const std::string sample =
            R"({"t": )" + std::to_string(i * 0.02) + R"(, "pitch_deg": -20})";
        (void)::sendto(socket_, sample.data(), sample.size(), 0,
                       reinterpret_cast<const sockaddr*>(&address), sizeof(address));
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    });
  }
  UdpPitchSender(const UdpPitchSender&) = delete;
  UdpPitchSender& operator=(const UdpPitchSender&) = delete;
  UdpPitchSender(UdpPitchSender&&) = delete;
  UdpPitchSender& operator=(UdpPitchSender&&) = delete;
  ~UdpPitchSender() {
    stop_.store(true);
    thread_.join();
    ::close(socket_);
  }
  [[nodiscard]] int port() const { return port_; }

 private:
  int socket_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

TEST(HostLibrary, ALiveImuOnAUdpPortReachesTheDecisionsWithItsAge) {
  host::Host embedded(sample_options());
  const UdpPitchSender sender;
  host::SourceOptions source = sample_source();
  source.imu = "udp://127.0.0.1:" + std::to_string(sender.port());
  source.realtime = true;
  source.max_frames = 15;
  embedded.open(source);
  int fresh = 0;
  while (const std::optional<host::Decision> decision = embedded.next()) {
    const nlohmann::json line = nlohmann::json::parse(decision->json);
    ASSERT_TRUE(line.contains("inputs")) << decision->json;
    const nlohmann::json& age = line["inputs"]["imu_age_ms"];
    if (age.is_number()) {
      EXPECT_LE(age.get<double>(), 500.0);
      ++fresh;
    }
  }
  EXPECT_EQ(embedded.finish().frames, 15U);
  EXPECT_GE(fresh, 5);

  source.imu = "udp://127.0.0.1:99999";
  try {
    embedded.open(source);
    ADD_FAILURE() << "a bad address was accepted";
  } catch (const host::Error& error) {
    EXPECT_NE(std::string(error.what()).find("imu 'udp://127.0.0.1:99999'"), std::string::npos)
        << error.what();
  }
}

}  // namespace
