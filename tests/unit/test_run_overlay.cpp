// `monocle run --overlay`: the real binary and agents on the bundled sample.
// The overlay is a picture of the decisions and never changes them; it holds
// one frame per decision; a file that cannot be written is bad input.
#include "sample_run.hpp"

#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using monocle::test::decisions_without_timing;
using monocle::test::HostRun;
using monocle::test::run_sample;
using monocle::test::TempDir;

constexpr size_t kSampleFrames = 150;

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
