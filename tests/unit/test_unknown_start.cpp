// The "unknown" start through the real binary and the real optical_flow
// plugin: on frame 0 flow has nothing to compare with, says so (confidence
// about 0), and the decision is written as "unknown" instead of a default
// answer; once it tracks, decisions are known.
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using monocle::test::TempDir;
using nlohmann::json;

TEST(UnknownStart, FirstFrameIsUnknownUntilAnAgentHasAnEstimate) {
  const TempDir dir;
  const monocle::test::HostRun run = monocle::test::run_host(
      {"run", "--config", std::string(MONOCLE_SOURCE_DIR) + "/config/ontology.yaml",
       "--plugin-path", MONOCLE_PLUGIN_DIR, "--source",
       std::string(MONOCLE_SOURCE_DIR) + "/tests/data/sample/video.avi", "--only", "optical_flow",
       "--max-frames", "20", "--out", (dir / "decisions.jsonl").string(), "--summary",
       (dir / "summary.json").string(), "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<json> lines = monocle::test::read_json_lines(dir / "decisions.jsonl");
  ASSERT_EQ(lines.size(), 20U);
  EXPECT_EQ(lines.front()["decision"], "unknown");
  EXPECT_EQ(lines.front()["obstacle"], false);
  EXPECT_TRUE(lines.front()["agent"].is_null());
  EXPECT_LE(lines.front()["agents"]["optical_flow"]["confidence"].get<double>(), 0.02);
  size_t known = 0;
  for (const json& line : lines) known += line["decision"] != "unknown" ? 1 : 0;
  EXPECT_GT(known, 10U) << "the textured tour should give flow an estimate soon";
  const json summary = json::parse(monocle::test::read_text(dir / "summary.json"));
  EXPECT_EQ(summary["unknown_frames"].get<size_t>(), lines.size() - known);
}

}  // namespace
