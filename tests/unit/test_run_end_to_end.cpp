// `monocle run` as a user runs it: the real binary, real plugins loaded
// through the ABI, a real YAML file and a real video, the JSONL parsed and
// checked line by line.
#include "host_process.hpp"

#include <monocle/agent_abi.h>

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace {

using monocle::test::read_json_lines;
using monocle::test::run_host;
using monocle::test::TempDir;
using monocle::test::write_text;

constexpr int kFrames = 24;

// Bright frames, then dark ones: the test agent reports dark = obstacle.
std::filesystem::path write_video(const TempDir& dir) {
  std::filesystem::path file = dir / "clip.avi";
  cv::VideoWriter writer(file.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 12.0,
                         cv::Size(96, 64));
  EXPECT_TRUE(writer.isOpened());
  for (int i = 0; i < kFrames; ++i) {
    cv::Mat frame(64, 96, CV_8UC3, cv::Scalar::all(i < kFrames / 2 ? 200 : 30));
    cv::putText(frame, std::to_string(i), {10, 40}, cv::FONT_HERSHEY_SIMPLEX, 1.0,
                cv::Scalar::all(128));
    writer.write(frame);
  }
  return file;
}

std::string plugin_dir() {
  return std::string(MONOCLE_TEST_PLUGIN_DIR) + "/good";
}

constexpr const char* kOntology = R"(version: 1
host:
  quarantine_after: 3
agents:
  test_good:
    weight: 1.0
    period: {min: 1, max: 1}   # every frame, whatever its confidence
    params:
      dark_below: 100
      confidence: 0.6
  test_failing:
    weight: 1.0
    params:
      how: throw
)";

TEST(RunEndToEnd, WritesOneValidDecisionPerFrame) {
  const TempDir dir;
  const auto video = write_video(dir);
  write_text(dir / "ontology.yaml", kOntology);
  const auto run =
      run_host({"run", "--config", (dir / "ontology.yaml").string(), "--source", video.string(),
                "--plugin-path", plugin_dir(), "--out", (dir / "out.jsonl").string(), "--summary",
                (dir / "summary.json").string(), "--messages", (dir / "messages.jsonl").string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto lines = read_json_lines(dir / "out.jsonl");
  ASSERT_EQ(lines.size(), static_cast<size_t>(kFrames));
  double last_t = -1.0;
  for (size_t i = 0; i < lines.size(); ++i) {
    const auto& line = lines[i];
    SCOPED_TRACE("frame " + std::to_string(i));
    EXPECT_EQ(line.at("schema"), 2);  // docs/output.md
    const std::string decision = line.at("decision").get<std::string>();
    EXPECT_TRUE(decision == "obstacle" || decision == "clear" || decision == "unknown") << decision;
    EXPECT_EQ(decision == "obstacle", line.at("obstacle").get<bool>());
    EXPECT_EQ(decision == "unknown", line.at("agent").is_null());
    EXPECT_EQ(line.at("frame").get<size_t>(), i);
    EXPECT_GT(line.at("t").get<double>(), last_t);
    last_t = line.at("t").get<double>();
    EXPECT_TRUE(line.at("obstacle").is_boolean());
    EXPECT_TRUE(line.at("confidence").is_number());
    EXPECT_TRUE(line.at("ttc_s").is_number() || line.at("ttc_s").is_null());
    // The failing agent throws every frame and is never chosen.
    EXPECT_EQ(line.at("agent"), "test_good");
    EXPECT_EQ(line.at("obstacle").get<bool>(), i >= kFrames / 2);
    const auto& good = line.at("agents").at("test_good");
    EXPECT_TRUE(good.at("ran").get<bool>());
    EXPECT_NEAR(good.at("confidence").get<double>(), 0.6, 1e-6);
    EXPECT_TRUE(good.at("cpu_ms").is_number());
    EXPECT_TRUE(good.at("ttc_s").is_number() || good.at("ttc_s").is_null());
    const auto& failing = line.at("agents").at("test_failing");
    EXPECT_FALSE(failing.at("ran").get<bool>());
    EXPECT_EQ(failing.value("quarantined", false), i >= 2);
  }
  EXPECT_NEAR(lines.back().at("t").get<double>(), (kFrames - 1) / 12.0, 0.01);

  const auto summary = nlohmann::json::parse(monocle::test::read_text(dir / "summary.json"));
  EXPECT_EQ(summary.at("schema"), 1);
  EXPECT_EQ(summary.at("frames"), kFrames);
  EXPECT_EQ(summary.at("obstacle_frames"), kFrames / 2);
  // From the source's opening (the media module loaded) to its first frame.
  ASSERT_TRUE(summary.contains("first_frame_ms")) << summary.dump(2);
  EXPECT_GT(summary.at("first_frame_ms").get<double>(), 0.0);
  // Agents are listed in ontology order.
  EXPECT_EQ(summary.at("agents").at(0).at("id"), "test_good");
  EXPECT_EQ(summary.at("agents").at(0).at("runs"), kFrames);
  EXPECT_EQ(summary.at("agents").at(1).at("id"), "test_failing");
  EXPECT_TRUE(summary.at("agents").at(1).at("quarantined").get<bool>());
  EXPECT_NE(run.err.find("QUARANTINED"), std::string::npos);

  const auto messages = read_json_lines(dir / "messages.jsonl");
  EXPECT_GE(messages.size(), static_cast<size_t>(kFrames));
  bool saw_quarantine = false;
  for (const auto& message : messages) saw_quarantine |= message.at("concept") == "quarantine";
  EXPECT_TRUE(saw_quarantine);
}

TEST(RunEndToEnd, OnlyRunsASingleAgent) {
  const TempDir dir;
  const auto video = write_video(dir);
  write_text(dir / "ontology.yaml", kOntology);
  const auto run = run_host({"run", "--config", (dir / "ontology.yaml").string(), "--source",
                             video.string(), "--plugin-path", plugin_dir(), "--only", "test_good",
                             "--out", (dir / "out.jsonl").string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto lines = read_json_lines(dir / "out.jsonl");
  ASSERT_EQ(lines.size(), static_cast<size_t>(kFrames));
  for (const auto& line : lines) {
    EXPECT_EQ(line.at("agents").size(), 1U);
    EXPECT_TRUE(line.at("agents").contains("test_good"));
  }
}

TEST(RunEndToEnd, DecisionsCanGoToStdout) {
  const TempDir dir;
  const auto video = write_video(dir);
  write_text(dir / "ontology.yaml", kOntology);
  const auto run = run_host({"run", "--config", (dir / "ontology.yaml").string(), "--source",
                             video.string(), "--plugin-path", plugin_dir(), "--only", "test_good",
                             "--out", "-", "--max-frames", "5", "--log-level", "off"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::istringstream out(run.out);
  std::string line;
  int count = 0;
  while (std::getline(out, line)) {
    EXPECT_EQ(nlohmann::json::parse(line).at("frame"), count);
    ++count;
  }
  EXPECT_EQ(count, 5);
}

TEST(RunEndToEnd, BadConfigNamesFileLineAndColumnAndExitsNonZero) {
  const TempDir dir;
  const auto video = write_video(dir);
  write_text(dir / "bad.yaml", "version: 1\nagents:\n  test_good:\n    wieght: 2\n");
  const auto run =
      run_host({"run", "--config", (dir / "bad.yaml").string(), "--source", video.string(),
                "--plugin-path", plugin_dir(), "--out", (dir / "out.jsonl").string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find((dir / "bad.yaml").string() + ":4:5"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("wieght"), std::string::npos) << run.err;
}

TEST(RunEndToEnd, StructuralAndParameterErrorsAreReportedTogether) {
  const TempDir dir;
  write_text(dir / "bad.yaml",
             "version: 1\nhost:\n  threds: 2\nagents:\n  test_good:\n    params:\n"
             "      dark_below: 300\n      mode: sideways\n");
  const auto run = run_host({"check", "--config", (dir / "bad.yaml").string(), "--plugin-path",
                             plugin_dir(), "--log-level", "off"});
  EXPECT_EQ(run.exit_code, 2);
  const std::string file = (dir / "bad.yaml").string();
  const auto line_of = [&](const std::string& mark) { return run.err.find(file + mark); };
  EXPECT_NE(line_of(":3:3: error: unknown key 'threds'"), std::string::npos) << run.err;
  EXPECT_NE(line_of(":7:19: error:"), std::string::npos) << run.err;  // dark_below out of range
  EXPECT_NE(line_of(":8:13: error:"), std::string::npos) << run.err;  // mode not a choice
  EXPECT_LT(line_of(":3:3:"), line_of(":7:19:"));                     // in file order
}

TEST(RunEndToEnd, SourceBreakingOffKeepsEveryDecisionAndExitsNonZero) {
  const TempDir dir;
  std::filesystem::create_directories(dir / "frames");
  for (int i = 0; i < 10; ++i) {
    const std::string name = (dir / "frames" / (std::to_string(i) + ".png")).string();
    if (i == 6) {
      write_text(name, "\x89PNG but not really");  // a broken image mid-folder
    } else {
      cv::imwrite(name, cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(i < 3 ? 200 : 30)));
    }
  }
  write_text(dir / "ontology.yaml", kOntology);
  const auto run =
      run_host({"run", "--config", (dir / "ontology.yaml").string(), "--source",
                (dir / "frames").string(), "--fps", "10", "--plugin-path", plugin_dir(), "--only",
                "test_good", "--out", (dir / "out.jsonl").string(), "--summary",
                (dir / "summary.json").string(), "--log-level", "error"});
  EXPECT_EQ(run.exit_code, 1) << run.err;
  const auto lines = read_json_lines(dir / "out.jsonl");
  ASSERT_EQ(lines.size(), 6U);  // frames 0..5, every one complete and valid
  EXPECT_EQ(lines.back().at("frame"), 5);
  const auto summary = nlohmann::json::parse(monocle::test::read_text(dir / "summary.json"));
  EXPECT_TRUE(summary.at("input_failed").get<bool>());
  EXPECT_NE(summary.at("end_reason").get<std::string>().find("6.png"), std::string::npos)
      << summary.at("end_reason");
}

TEST(RunEndToEnd, MissingSourceIsAClearError) {
  const TempDir dir;
  write_text(dir / "ontology.yaml", kOntology);
  const auto run = run_host({"run", "--config", (dir / "ontology.yaml").string(), "--source",
                             (dir / "nope.mp4").string(), "--plugin-path", plugin_dir(), "--out",
                             (dir / "out.jsonl").string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("nope.mp4"), std::string::npos) << run.err;
}

TEST(RunEndToEnd, UnknownAgentListsTheAgentsFound) {
  const TempDir dir;
  const auto video = write_video(dir);
  write_text(dir / "ontology.yaml", "version: 1\nagents:\n  optical_flaw: {}\n");
  const auto run = run_host(
      {"check", "--config", (dir / "ontology.yaml").string(), "--plugin-path", plugin_dir()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("optical_flaw"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("test_good"), std::string::npos) << run.err;
}

TEST(RunEndToEnd, PluginsCommandListsIdsVersionsAndParameters) {
  const auto run = run_host({"plugins", "--plugin-path", plugin_dir(), "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto listing = nlohmann::json::parse(run.out);
  // The given folder is searched first; the shipped agents follow it.
  EXPECT_EQ(listing.at("folders").at(0).get<std::string>(),
            std::filesystem::absolute(plugin_dir()).lexically_normal().string());
  std::vector<nlohmann::json> given;
  for (const auto& plugin : listing.at("plugins")) {
    const std::filesystem::path file = plugin.at("file").get<std::string>();
    if (file.parent_path() == std::filesystem::absolute(plugin_dir()).lexically_normal()) {
      given.push_back(plugin);
    }
  }
  ASSERT_EQ(given.size(), 2U);
  const auto& good = given.at(1);
  EXPECT_EQ(good.at("id"), "test_good");
  EXPECT_EQ(good.at("version"), "1.0.0");
  EXPECT_EQ(good.at("abi"), MONOCLE_ABI_VERSION);  // built against these headers
  EXPECT_EQ(good.at("params").at(0).at("key"), "dark_below");
}

TEST(RunEndToEnd, PluginsCommandWithAnIdShowsThatPluginOnly) {
  const auto one = run_host({"plugins", "test_good", "--plugin-path", plugin_dir(), "--json"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const auto listing = nlohmann::json::parse(one.out);
  ASSERT_EQ(listing.at("plugins").size(), 1U);
  EXPECT_EQ(listing.at("plugins").at(0).at("id"), "test_good");

  const auto text = run_host({"plugins", "test_good", "--plugin-path", plugin_dir()});
  EXPECT_NE(text.out.find("dark_below"), std::string::npos) << text.out;

  const auto unknown = run_host({"plugins", "test_gooood", "--plugin-path", plugin_dir()});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("no plugin provides agent 'test_gooood'; agents found:"),
            std::string::npos)
      << unknown.err;
  EXPECT_NE(unknown.err.find("test_good"), std::string::npos) << unknown.err;
}

TEST(RunEndToEnd, PluginsCommandReportsBrokenPluginsAndFails) {
  const auto run =
      run_host({"plugins", "--plugin-path", std::string(MONOCLE_TEST_PLUGIN_DIR) + "/abi"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.out.find("speaks another ABI version"), std::string::npos) << run.out;
}

}  // namespace
