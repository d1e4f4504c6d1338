// `monocle run` with the default ontology and the real agents on the real
// clips beside the project: one valid decision line per frame, the agents
// and the message space visible, for both schedules.
#include "host_process.hpp"

#include <gtest/gtest.h>

namespace {

using monocle::test::read_json_lines;
using monocle::test::run_host;
using monocle::test::TempDir;

const std::filesystem::path kData(MONOCLE_SHARED_DATA_DIR);
const std::string kConfig = std::string(MONOCLE_SOURCE_DIR) + "/config/ontology.yaml";

struct Clip {
  std::string name;
  std::vector<std::string> source_args;
  size_t frames;
};

class RealClip : public ::testing::TestWithParam<std::tuple<Clip, std::string>> {};

TEST_P(RealClip, WritesOneValidLinePerFrame) {
  const auto& [clip, schedule] = GetParam();
  if (!std::filesystem::exists(kData / clip.source_args[0])) GTEST_SKIP() << "no " << clip.name;
  const TempDir dir;
  std::vector<std::string> args = {"run", "--config", kConfig, "--source",
                                   (kData / clip.source_args[0]).string()};
  for (size_t i = 1; i < clip.source_args.size(); ++i) {
    const std::string& arg = clip.source_args[i];
    args.push_back(arg.rfind("--", 0) == 0 || arg.find('/') == std::string::npos
                       ? arg
                       : (kData / arg).string());
  }
  for (const std::string& arg :
       {std::string("--schedule"), schedule, std::string("--out"), (dir / "out.jsonl").string(),
        std::string("--messages"), (dir / "messages.jsonl").string(), std::string("--summary"),
        (dir / "summary.json").string(), std::string("--log-level"), std::string("warn")}) {
    args.push_back(arg);
  }
  const auto run = run_host(args);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto lines = read_json_lines(dir / "out.jsonl");
  ASSERT_EQ(lines.size(), clip.frames);
  for (size_t i = 0; i < lines.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    EXPECT_EQ(lines[i].at("frame").get<size_t>(), i);
    EXPECT_TRUE(lines[i].at("obstacle").is_boolean());
    EXPECT_TRUE(lines[i].at("agent").is_string() || lines[i].at("agent").is_null());
    const auto& agents = lines[i].at("agents");
    for (const char* id : {"optical_flow", "appearance_variation", "floor_detection"}) {
      ASSERT_TRUE(agents.contains(id)) << id;
      EXPECT_TRUE(agents.at(id).at("ran").is_boolean());
      EXPECT_TRUE(agents.at(id).at("cpu_ms").is_number());
      EXPECT_FALSE(agents.at(id).contains("error")) << agents.at(id).at("error");
    }
  }
  const auto messages = read_json_lines(dir / "messages.jsonl");
  EXPECT_GE(messages.size(), clip.frames * 2);  // results and a decision per frame at least
  const auto summary = nlohmann::json::parse(monocle::test::read_text(dir / "summary.json"));
  EXPECT_EQ(summary.at("frames"), clip.frames);
  EXPECT_EQ(summary.at("schedule"), schedule);
}

INSTANTIATE_TEST_SUITE_P(
    SharedData, RealClip,
    ::testing::Combine(
        ::testing::Values(Clip{"castle_simu", {"castle_simu/frames", "--fps", "10"}, 40},
                          Clip{"visp_cube_floor",
                               {"visp_cube_floor/frames", "--fps", "25", "--imu",
                                "visp_cube_floor/imu.csv"},
                               80},
                          Clip{"cup_plain_wall", {"cup_plain_wall/cup.mp4"}, 217}),
        ::testing::Values(std::string("adaptive"), std::string("all-threads"))),
    [](const auto& param_info) {
      std::string name = std::get<0>(param_info.param).name + "_" + std::get<1>(param_info.param);
      for (char& c : name)
        if (c == '-') c = '_';
      return name;
    });

}  // namespace
