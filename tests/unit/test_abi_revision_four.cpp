// ABI revision 4 through the real binary: agents declare what they read in
// their descriptor, and the host derives only that, once per frame. The small
// gray image reaches an agent that reads it (in process, through a runner's
// shared memory, and through the realtime copy), made exactly as the SDK's
// own reduction would make it; no agent reading colour gives a gray image;
// a revision-1 plugin, which cannot say, keeps the colour for everyone.
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using monocle::test::TempDir;
using nlohmann::json;

fs::path plugin_folder(const TempDir& dir) {
  return monocle::test::plugin_folder_of(dir.path(), {"frames/monocle_agent_frame_probe.so",
                                                      "frames/monocle_agent_frame_probe_gray.so",
                                                      "frozen_v1/monocle_agent_frozen_v1.so"});
}

// Runs the bundled 320x240 sample with the agents of `agents_yaml` (by
// default every agent every frame) and returns the decision lines.
std::vector<json> run_with(const TempDir& dir, const std::string& agents_yaml,
                           const std::vector<std::string>& extra = {},
                           const std::string& schedule = "all-threads") {
  std::vector<std::string> options{"--schedule", schedule};
  options.insert(options.end(), extra.begin(), extra.end());
  return monocle::test::run_sample(dir.path(), "version: 1\nagents:\n" + agents_yaml,
                                   plugin_folder(dir), 4, options);
}

const json& values_of(const json& line, const char* agent) {
  return line["agents"][agent]["values"];
}

// Every frame on which the probe ran saw the sample's small gray image.
void expect_small_gray_of_the_sample(const std::vector<json>& lines) {
  ASSERT_EQ(lines.size(), 4U);
  int ran = 0;
  for (const json& line : lines) {
    if (!line["agents"]["frame_probe"]["ran"].get<bool>()) continue;
    ++ran;
    const json& values = values_of(line, "frame_probe");
    EXPECT_EQ(values["has_small_gray"], 1.0) << line.dump();
    EXPECT_EQ(values["small_factor"], 2.0) << "320 px / 160 px";
    EXPECT_EQ(values["small_width"], 160.0);
    EXPECT_EQ(values["small_height"], 120.0);
    EXPECT_EQ(values["small_gray_difference"], 0.0) << "the SDK's own reduction, exactly";
  }
  EXPECT_GT(ran, 0);
}

TEST(AbiRevisionFour, SmallGrayReachesTheAgentThatReadsIt) {
  const TempDir dir;
  const std::vector<json> lines = run_with(dir, "  frame_probe: {}\n");
  expect_small_gray_of_the_sample(lines);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(values_of(lines.front(), "frame_probe")["image_colour"], 0.0)
      << "no agent reads colour: the image is the gray plane";
  EXPECT_EQ(values_of(lines.front(), "frame_probe")["image_width"], 320.0);
}

TEST(AbiRevisionFour, SmallGrayCrossesIntoAnAgentsOwnProcess) {
  const TempDir dir;
  expect_small_gray_of_the_sample(run_with(dir, "  frame_probe: {isolation: process}\n"));
}

// The adaptive schedule copies a realtime frame for each agent (the source
// reuses its buffers while a slow agent works): the small image is copied too.
TEST(AbiRevisionFour, SmallGrayReachesTheAgentOnARealtimeRun) {
  const TempDir dir;
  expect_small_gray_of_the_sample(run_with(dir, "  frame_probe: {}\n", {"--realtime"}, "adaptive"));
}

TEST(AbiRevisionFour, NothingIsDerivedThatNoAgentReads) {
  const TempDir dir;
  const std::vector<json> lines = run_with(dir, "  frame_probe_gray: {}\n");
  ASSERT_EQ(lines.size(), 4U);
  for (const json& line : lines) {
    const json& values = values_of(line, "frame_probe_gray");
    EXPECT_EQ(values["has_small_gray"], 0.0) << line.dump();
    EXPECT_EQ(values["small_factor"], 0.0);
    EXPECT_EQ(values["image_colour"], 0.0);
  }
}

TEST(AbiRevisionFour, ARevisionOnePluginKeepsTheColourForEveryone) {
  const TempDir dir;
  const std::vector<json> lines = run_with(dir, "  frame_probe_gray: {}\n  frozen_v1: {}\n");
  ASSERT_EQ(lines.size(), 4U);
  for (const json& line : lines) {
    EXPECT_TRUE(line["agents"].contains("frozen_v1")) << line.dump();
    EXPECT_EQ(values_of(line, "frame_probe_gray")["image_colour"], 1.0)
        << "an older plugin may read colour: the host cannot take it away";
  }
}

}  // namespace
