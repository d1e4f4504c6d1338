// `monocle run --overlay`: the real binary and agents on the bundled sample.
// The overlay is a picture of the decisions and never changes them; it holds
// one frame per decision; a file that cannot be written is bad input.
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using monocle::test::HostRun;
using monocle::test::read_json_lines;
using monocle::test::run_host;
using monocle::test::TempDir;

const fs::path kSource = MONOCLE_SOURCE_DIR;
constexpr size_t kSampleFrames = 150;

HostRun run_sample(const fs::path& out, const std::vector<std::string>& extra) {
  std::vector<std::string> args{"run",
                                "--config",
                                (kSource / "config/ontology.yaml").string(),
                                "--source",
                                (kSource / "tests/data/sample/video.avi").string(),
                                "--imu",
                                (kSource / "tests/data/sample/imu.csv").string(),
                                "--plugin-path",
                                MONOCLE_PLUGIN_DIR,
                                "--out",
                                out.string(),
                                "--log-level",
                                "error"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_host(args);
}

// The decision lines without the CPU times (the one field that depends on
// the machine's timing), as text.
std::vector<std::string> decisions_without_timing(const fs::path& file) {
  std::vector<std::string> lines;
  for (nlohmann::json line : read_json_lines(file)) {
    for (auto& [id, agent] : line.at("agents").items()) agent.erase("cpu_ms");
    lines.push_back(line.dump());
  }
  return lines;
}

struct VideoRead {
  size_t frames = 0;
  cv::Size size;
};

VideoRead read_back(const fs::path& file) {
  cv::VideoCapture capture(file.string(), cv::CAP_FFMPEG);
  EXPECT_TRUE(capture.isOpened()) << file;
  VideoRead read;
  cv::Mat frame;
  while (capture.read(frame)) {
    if (read.frames == 0) read.size = frame.size();
    ++read.frames;
  }
  return read;
}

TEST(RunOverlay, DecisionsAreTheSameWithAndWithoutAnOverlay) {
  const TempDir dir;
  const HostRun plain = run_sample(dir / "plain.jsonl", {});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const std::vector<std::string> expected = decisions_without_timing(dir / "plain.jsonl");
  ASSERT_EQ(expected.size(), kSampleFrames);
  for (const char* name : {"overlay.mp4", "overlay.avi"}) {
    SCOPED_TRACE(name);
    const fs::path out = dir / (std::string(name) + ".jsonl");
    const HostRun drawn = run_sample(out, {"--overlay", (dir / name).string()});
    ASSERT_EQ(drawn.exit_code, 0) << drawn.err;
    EXPECT_EQ(decisions_without_timing(out), expected);
    // One overlay frame per decision, the frame with the panel below it.
    const VideoRead video = read_back(dir / name);
    EXPECT_EQ(video.frames, expected.size());
    EXPECT_EQ(video.size.width, 320);
    EXPECT_GT(video.size.height, 240);
  }
}

TEST(RunOverlay, AFileThatCannotBeWrittenIsBadInputNamingIt) {
  const TempDir dir;
  const fs::path nowhere = dir / "no such folder" / "overlay.mp4";
  const HostRun run = run_sample(dir / "out.jsonl", {"--overlay", nowhere.string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(nowhere.string() + ": error: --overlay: cannot write"), std::string::npos)
      << run.err;
}

TEST(RunOverlay, OnlyMp4AndAviAreAccepted) {
  const TempDir dir;
  const fs::path mkv = dir / "overlay.mkv";
  const HostRun run = run_sample(dir / "out.jsonl", {"--overlay", mkv.string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(mkv.string() + ": error: --overlay: the file must end in .mp4 or .avi"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(mkv));
}

}  // namespace
