// The end-of-video rule: a container's frame count is an estimate (variable
// frame rate is normal), so only a shortfall that time confirms is a cut.
#include "monocle/hardware/video_end.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace monocle {
namespace {

VideoEnd end_of(uint64_t decoded, double announced, double fps, std::optional<double> last_s) {
  VideoEnd end;
  end.decoded_frames = decoded;
  end.announced_frames = announced;
  end.announced_fps = fps;
  end.last_frame_s = last_s;
  return end;
}

TEST(VideoEnd, VariableFrameRateFileReadToItsDurationIsWhole) {
  // The file: 120 frames over 9.3 s, its count estimated from the
  // duration at the stream's nominal 1000 fps time base.
  EXPECT_EQ(video_cut_short(end_of(120, 9295, 1000.0, 9.21)), std::nullopt);
  // A slow last frame (a 0.2 s still) may start well before the end.
  EXPECT_EQ(video_cut_short(end_of(120, 9295, 1000.0, 9.1)), std::nullopt);
}

TEST(VideoEnd, FewerFramesAndFewerSecondsIsACut) {
  const std::optional<std::string> cut = video_cut_short(end_of(15, 30, 25.0, 0.56));
  ASSERT_TRUE(cut.has_value());
  EXPECT_NE(cut->find("stopped after 15 of 30 frames, at 0.56 s of 1.20 s"), std::string::npos)
      << *cut;
  EXPECT_NE(cut->find("truncated"), std::string::npos) << *cut;
  EXPECT_TRUE(video_cut_short(end_of(120, 9295, 1000.0, 4.0)).has_value());
}

TEST(VideoEnd, WithoutTimesOrRateTheCountDecides) {
  EXPECT_TRUE(video_cut_short(end_of(15, 30, 25.0, std::nullopt)).has_value());
  EXPECT_TRUE(video_cut_short(end_of(15, 30, 0.0, 1.16)).has_value());
}

TEST(VideoEnd, UnknownCountOrOneFrameShortIsWhole) {
  EXPECT_EQ(video_cut_short(end_of(15, 0.0, 25.0, 0.56)), std::nullopt);
  EXPECT_EQ(video_cut_short(end_of(15, std::nan(""), 25.0, 0.56)), std::nullopt);
  EXPECT_EQ(video_cut_short(end_of(29, 30, 25.0, 1.12)), std::nullopt);
  EXPECT_EQ(video_cut_short(end_of(30, 30, 25.0, 1.16)), std::nullopt);
}

}  // namespace
}  // namespace monocle
