// The progress line's text (output/progress.hpp): what a file with a known
// length, one without, and a live source show.
#include <monocle/output/progress.hpp>

#include <gtest/gtest.h>

#include <string>

namespace {

using monocle::progress_text;
using monocle::ProgressState;

ProgressState state(uint64_t frames, std::optional<uint64_t> total, double elapsed_s,
                    bool live = false) {
  ProgressState s;
  s.frames = frames;
  s.total = total;
  s.obstacle_frames = 12;
  s.elapsed_s = elapsed_s;
  s.live = live;
  return s;
}

TEST(ProgressText, FileWithAKnownLengthShowsABarRateAndTimeLeft) {
  // 75 of 150 in 5 s: 15 fps, 75 frames left = 5 s.
  EXPECT_EQ(progress_text(state(75, 150, 5.0)),
            "monocle  75/150 [##########..........]  50%  15.0 fps  ETA 0:05  obstacles 12");
  EXPECT_EQ(progress_text(state(150, 150, 10.0)),
            "monocle 150/150 [####################] 100%  15.0 fps  ETA 0:00  obstacles 12");
  // No time yet: no rate, no estimate.
  EXPECT_EQ(progress_text(state(0, 150, 0.0)),
            "monocle   0/150 [....................]   0%  0.0 fps  ETA -  obstacles 12");
}

TEST(ProgressText, LongRunsShowHoursAndAFileLongerThanAnnouncedStopsTheBar) {
  EXPECT_NE(progress_text(state(1, 100000, 1.0)).find("ETA 27:46:39"), std::string::npos);
  EXPECT_EQ(progress_text(state(160, 150, 10.0)),
            "monocle 160/150 [####################] 100%  16.0 fps  ETA -  obstacles 12");
}

TEST(ProgressText, LiveSourcesAndUnknownLengthsShowFramesAndRateOnly) {
  EXPECT_EQ(progress_text(state(300, std::nullopt, 10.0, true)),
            "monocle 300 frames  30.0 fps  0:10  obstacles 12");
  EXPECT_EQ(progress_text(state(300, std::nullopt, 75.0)),
            "monocle 300 frames  4.0 fps  1:15  obstacles 12");
  // A camera never counts down, whatever it is given.
  EXPECT_EQ(progress_text(state(300, 1000, 10.0, true)).find("ETA"), std::string::npos);
}

TEST(ProgressText, DroppedFramesAreShownOnceThereAreAny) {
  ProgressState live = state(300, std::nullopt, 10.0, true);
  EXPECT_EQ(progress_text(live).find("dropped"), std::string::npos);
  live.dropped_frames = 450;
  EXPECT_EQ(progress_text(live), "monocle 300 frames  30.0 fps  0:10  obstacles 12  dropped 450");
}

TEST(ProgressText, StaysNarrowerThanTheTerminal) {
  const std::string text = progress_text(state(75, 150, 5.0), 40);
  EXPECT_EQ(text.size(), 39U);
  EXPECT_EQ(text, progress_text(state(75, 150, 5.0)).substr(0, 39));
}

}  // namespace
