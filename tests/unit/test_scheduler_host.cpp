// Both schedules through the real binary with the real agents on a clip the
// test writes: the same JSONL schema, and adaptive replays that repeat
// their decisions exactly.
#include "flow_scenes.hpp"
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <set>

namespace {

namespace fs = std::filesystem;
using monocle::test::TempDir;
using nlohmann::json;

// A textured wall the camera approaches, then a plain wall: the agents'
// confidences change, so the adaptive rates do too.
fs::path write_clip(const TempDir& dir) {
  fs::path file = dir / "clip.avi";
  const cv::Size size{320, 240};
  cv::VideoWriter writer(file.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                         20.0, size);
  if (!writer.isOpened()) throw std::runtime_error("cannot write " + file.string());
  monocle::test::ApproachSpec approach;
  approach.frame_size = size;
  approach.fps = 20.0;
  approach.frames = 40;
  cv::Mat bgr;
  for (const auto& frame : monocle::test::approach_sequence(approach)) {
    cv::cvtColor(frame.image, bgr, cv::COLOR_GRAY2BGR);
    writer.write(bgr);
  }
  for (const auto& frame : monocle::test::plain_wall_sequence(size, 20, 20.0, 2.0, 3)) {
    cv::cvtColor(frame.image, bgr, cv::COLOR_GRAY2BGR);
    writer.write(bgr);
  }
  return file;
}

std::vector<json> run(const TempDir& dir, const fs::path& clip, const std::string& schedule,
                      const std::string& name) {
  const fs::path out = dir / (name + ".jsonl");
  const monocle::test::HostRun result = monocle::test::run_host(
      {"run", "--config", std::string(MONOCLE_SOURCE_DIR) + "/config/ontology.yaml",
       "--plugin-path", MONOCLE_PLUGIN_DIR, "--source", clip.string(), "--schedule", schedule,
       "--out", out.string(), "--log-level", "warn"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  return monocle::test::read_json_lines(out);
}

std::set<std::string> keys_of(const json& object) {
  std::set<std::string> keys;
  for (const auto& [key, value] : object.items()) keys.insert(key);
  return keys;
}

// Keys every agent entry has whatever happened (region, values, error and
// quarantined appear only when there is something to say).
const std::set<std::string> kAgentKeys = {"ran",   "confidence", "gate_confidence", "obstacle",
                                          "ttc_s", "age",        "period",          "cpu_ms"};

json without_cpu(json line) {
  for (auto& agent : line["agents"]) agent.erase("cpu_ms");
  return line;
}

class SchedulesOnAClip : public ::testing::Test {
 protected:
  void SetUp() override { clip_ = write_clip(dir_); }
  TempDir dir_;
  fs::path clip_;
};

TEST_F(SchedulesOnAClip, AdaptiveAndAllThreadsWriteTheSameSchema) {
  const std::vector<json> adaptive = run(dir_, clip_, "adaptive", "adaptive");
  const std::vector<json> all = run(dir_, clip_, "all-threads", "all");
  ASSERT_EQ(adaptive.size(), 60U);
  ASSERT_EQ(all.size(), adaptive.size());
  int adaptive_runs = 0;
  int all_runs = 0;
  for (size_t i = 0; i < adaptive.size(); ++i) {
    EXPECT_EQ(keys_of(adaptive[i]), keys_of(all[i])) << "line " << i;
    EXPECT_EQ(keys_of(adaptive[i]["why"]), keys_of(all[i]["why"]));
    EXPECT_EQ(adaptive[i]["frame"], all[i]["frame"]);
    ASSERT_EQ(keys_of(adaptive[i]["agents"]), keys_of(all[i]["agents"]));
    EXPECT_EQ(adaptive[i]["agents"].size(), 3U);
    for (const auto& [id, agent] : adaptive[i]["agents"].items()) {
      const json& baseline = all[i]["agents"][id];
      for (const std::string& key : kAgentKeys) {
        EXPECT_TRUE(agent.contains(key)) << "adaptive line " << i << " " << id << " lacks " << key;
        EXPECT_TRUE(baseline.contains(key))
            << "all-threads line " << i << " " << id << " lacks " << key;
      }
      EXPECT_EQ(baseline["period"], 1);
      EXPECT_TRUE(baseline["ran"].get<bool>());
      adaptive_runs += agent["ran"].get<bool>() ? 1 : 0;
      all_runs += baseline["ran"].get<bool>() ? 1 : 0;
    }
  }
  // The point of the adaptive schedule: fewer full estimations.
  EXPECT_LT(adaptive_runs, all_runs);
}

TEST_F(SchedulesOnAClip, AdaptiveReplaysGiveIdenticalDecisions) {
  const std::vector<json> first = run(dir_, clip_, "adaptive", "first");
  const std::vector<json> second = run(dir_, clip_, "adaptive", "second");
  ASSERT_EQ(first.size(), 60U);
  ASSERT_EQ(second.size(), first.size());
  for (size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(without_cpu(first[i]), without_cpu(second[i])) << "line " << i;
  }
}

}  // namespace
