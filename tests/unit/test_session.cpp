// A Session built from a prepared host and driven frame by frame, in memory,
// with the real agents on the bundled sample: what `monocle eval` relies on.
#include <monocle/base/diagnostics.hpp>
#include <monocle/output/decision_json.hpp>
#include <monocle/run/host_setup.hpp>
#include <monocle/run/session.hpp>

#include <gtest/gtest.h>
#include <opencv2/core/utility.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

monocle::PreparedHost prepared_host() {
  monocle::HostSetupOptions setup;
  setup.config = fs::path(MONOCLE_SOURCE_DIR) / "config" / "ontology.yaml";
  setup.plugin_paths = {fs::path(MONOCLE_PLUGIN_DIR)};
  setup.log_level_from_command_line = true;  // keep the test's log level
  return monocle::prepare_host(setup);
}

std::unique_ptr<monocle::FrameSource> sample() {
  monocle::SourceOptions source;
  source.source = (fs::path(MONOCLE_SOURCE_DIR) / "tests/data/sample/video.avi").string();
  source.imu = fs::path(MONOCLE_SOURCE_DIR) / "tests/data/sample/imu.csv";
  return monocle::open_frame_source(source);
}

TEST(Session, SetsOpenCvsThreadsFromTheOntology) {
  monocle::PreparedHost host = prepared_host();
  host.ontology.host.opencv_threads = 1;  // the shipped value
  cv::setNumThreads(-1);
  { const monocle::Session session(host, sample(), {}); }
  EXPECT_EQ(cv::getNumThreads(), 1) << "each OpenCV call on the agent's own worker";
  host.ontology.host.opencv_threads = 0;  // OpenCV's own default
  { const monocle::Session session(host, sample(), {}); }
  const int after_zero = cv::getNumThreads();
  cv::setNumThreads(-1);
  EXPECT_EQ(after_zero, cv::getNumThreads()) << "0 leaves OpenCV's default";
}

// Every decision line of a session, and its summary.
struct Driven {
  std::vector<std::string> lines;
  monocle::RunSummary summary;
};

Driven drive(const monocle::PreparedHost& host, const monocle::SessionOptions& options) {
  monocle::Session session(host, sample(), options);
  Driven driven;
  while (const monocle::FrameRecord* record = session.step()) {
    nlohmann::json line = monocle::to_json(*record);
    for (auto& agent : line["agents"]) agent.erase("cpu_ms");  // timing varies
    driven.lines.push_back(line.dump());
  }
  EXPECT_EQ(session.step(), nullptr) << "a finished session stays finished";
  driven.summary = session.finish();
  return driven;
}

TEST(Session, StepsEveryFrameOfTheSourceThenReportsTheEnd) {
  const monocle::PreparedHost host = prepared_host();
  const Driven driven = drive(host, {});
  EXPECT_EQ(driven.lines.size(), 150U);  // the bundled tour
  EXPECT_EQ(driven.summary.frames, 150U);
  EXPECT_EQ(driven.summary.end_reason, "end of input");
  EXPECT_FALSE(driven.summary.input_failed);
  ASSERT_EQ(driven.summary.agents.size(), host.active_ids.size());
  for (const monocle::AgentRunStats& agent : driven.summary.agents) {
    EXPECT_EQ(agent.evaluations, 150U) << agent.id;
    EXPECT_GT(agent.runs, 0U) << agent.id;
  }
}

TEST(Session, SessionsSharingOnePreparedHostDecideTheSame) {
  const monocle::PreparedHost host = prepared_host();
  const Driven first = drive(host, {});
  const Driven second = drive(host, {});
  EXPECT_EQ(first.lines, second.lines);
}

TEST(Session, OnlyRunsOneActiveAgentAlone) {
  const monocle::PreparedHost host = prepared_host();
  monocle::SessionOptions options;
  options.only = "optical_flow";
  options.max_frames = 12;
  const Driven driven = drive(host, options);
  EXPECT_EQ(driven.lines.size(), 12U);
  EXPECT_EQ(driven.summary.end_reason, "--max-frames");
  ASSERT_EQ(driven.summary.agents.size(), 1U);
  EXPECT_EQ(driven.summary.agents[0].id, "optical_flow");
  for (const std::string& line : driven.lines) {
    const nlohmann::json decision = nlohmann::json::parse(line);
    ASSERT_EQ(decision["agents"].size(), 1U) << line;
    EXPECT_TRUE(decision["agents"].contains("optical_flow")) << line;
  }
}

TEST(Session, OnlyAnAgentThatIsNotActiveIsBadInput) {
  const monocle::PreparedHost host = prepared_host();
  monocle::SessionOptions options;
  options.only = "no_such_agent";
  try {
    const monocle::Session session(host, sample(), options);
    FAIL() << "an unknown --only agent was accepted";
  } catch (const monocle::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("no_such_agent: not an active agent"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
