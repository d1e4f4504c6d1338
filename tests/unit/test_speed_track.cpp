// SpeedTrack (odometry CSV t,speed_mps) and the speed the hardware agent
// attaches to every frame from --odometry or --speed.
#include "host_process.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/hardware/frame_source.hpp"
#include "monocle/hardware/speed_track.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using monocle::InputError;
using monocle::SpeedTrack;
using monocle::test::TempDir;

const std::string kSample = std::string(MONOCLE_SOURCE_DIR) + "/tests/data/sample/video.avi";

std::string load_errors(const TempDir& dir, const std::string& content) {
  monocle::test::write_text(dir / "odometry.csv", content);
  try {
    (void)SpeedTrack::load(dir / "odometry.csv");
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(SpeedTrack, InterpolatesAndClamps) {
  const TempDir dir;
  monocle::test::write_text(dir / "odometry.csv", "t,speed_mps\n0,0\n2,1.0\n4,1.0\n");
  const SpeedTrack track = SpeedTrack::load(dir / "odometry.csv");
  EXPECT_DOUBLE_EQ(track.at(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(track.at(1.0), 0.5);
  EXPECT_DOUBLE_EQ(track.at(3.0), 1.0);
  EXPECT_DOUBLE_EQ(track.at(10.0), 1.0);
}

TEST(SpeedTrack, ProblemsNameTheLineAndWhatToDo) {
  const TempDir dir;
  const std::string file = (dir / "odometry.csv").string();
  EXPECT_EQ(load_errors(dir, "time,speed\n0,1\n"),
            file +
                ":1:1: error: expected the header 't,speed_mps', found 'time,speed'; the "
                "first line must name the columns t (seconds from the first frame) and "
                "speed_mps");
  EXPECT_EQ(load_errors(dir, "t,speed_mps\n0,360\n1,1\n0.5,nan\n"),
            file +
                ":2:3: error: speed_mps 360 is outside -100..100 (metres per second forward, "
                "negative when reversing); is it in m/s?\n" +
                file +
                ":4:5: error: speed_mps is 'nan', not a finite number; write it as a "
                "decimal such as -12.5\n" +
                file +
                ":4:1: error: t goes backwards (0.5 after 1.000000 on line 3); rows must "
                "be sorted by time");
  EXPECT_NE(load_errors(dir, "").find("the file is empty"), std::string::npos);
}

TEST(SpeedTrack, MissingFileNamesTheOption) {
  const TempDir dir;
  try {
    (void)SpeedTrack::load(dir / "absent.csv");
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("check the path given to --odometry"),
              std::string::npos)
        << error.what();
  }
}

TEST(FrameSourceSpeed, EveryFrameCarriesTheSpeed) {
  const TempDir dir;
  monocle::test::write_text(dir / "odometry.csv", "t,speed_mps\n0,0\n10,2\n");
  monocle::SourceOptions options;
  options.source = kSample;
  options.odometry = dir / "odometry.csv";
  const auto source = monocle::open_frame_source(options);
  monocle::CapturedFrame frame;
  int frames = 0;
  while (source->next(frame)) {
    ASSERT_TRUE(frame.speed_mps.has_value());
    EXPECT_NEAR(*frame.speed_mps, 0.2 * frame.timestamp_s, 1e-9);
    ++frames;
  }
  EXPECT_EQ(frames, 150);
}

TEST(FrameSourceSpeed, FixedSpeedAndNoSpeed) {
  monocle::SourceOptions options;
  options.source = kSample;
  options.fixed_speed_mps = 0.7;
  monocle::CapturedFrame frame;
  ASSERT_TRUE(monocle::open_frame_source(options)->next(frame));
  EXPECT_EQ(frame.speed_mps, 0.7);
  options.fixed_speed_mps.reset();
  ASSERT_TRUE(monocle::open_frame_source(options)->next(frame));
  EXPECT_FALSE(frame.speed_mps.has_value());
}

TEST(FrameSourceSpeed, OdometryAndSpeedTogetherIsAnError) {
  const TempDir dir;
  monocle::test::write_text(dir / "odometry.csv", "t,speed_mps\n0,1\n");
  monocle::SourceOptions options;
  options.source = kSample;
  options.odometry = dir / "odometry.csv";
  options.fixed_speed_mps = 1.0;
  EXPECT_THROW((void)monocle::open_frame_source(options), InputError);
}

TEST(RunOptions, SpeedFlagsAreChecked) {
  const monocle::test::HostRun both = monocle::test::run_host(
      {"run", "--config", std::string(MONOCLE_SOURCE_DIR) + "/config/ontology.yaml", "--source",
       kSample, "--odometry", "x.csv", "--speed", "1"});
  EXPECT_EQ(both.exit_code, 2) << both.err;
  EXPECT_NE(both.err.find("--odometry and --speed both give the speed"), std::string::npos)
      << both.err;
  const monocle::test::HostRun fast = monocle::test::run_host(
      {"run", "--config", std::string(MONOCLE_SOURCE_DIR) + "/config/ontology.yaml", "--source",
       kSample, "--speed", "250"});
  EXPECT_EQ(fast.exit_code, 2) << fast.err;
  EXPECT_NE(fast.err.find("--speed must be within -100..100 m/s"), std::string::npos) << fast.err;
}

}  // namespace
