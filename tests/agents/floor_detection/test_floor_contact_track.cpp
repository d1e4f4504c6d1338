// floor_detection's contact track: the closing speed and carried distance of
// the distance ahead, from the distances of the last second. The agent's
// shipped settings: a 1 s window, a new track past a 35 % jump.
#include "contact_track.hpp"

#include <gtest/gtest.h>

#include <optional>

namespace {

using monocle::agents::floor_detection::ContactTrack;

constexpr double kWindowS = 1.0;
constexpr double kMaxJump = 0.35;
constexpr double kFrameS = 1.0 / 15.0;

TEST(FloorContactTrack, AStraightApproachGivesItsSpeed) {
  ContactTrack track(kWindowS, kMaxJump);
  for (int frame = 0; frame < 12; ++frame)
    track.add(frame * kFrameS, 6.0 - (1.2 * frame * kFrameS));
  const std::optional<double> closing = track.closing_speed();
  ASSERT_TRUE(closing.has_value());
  EXPECT_NEAR(*closing, 1.2, 1e-9);
  const std::optional<double> carried = track.carried_to(12 * kFrameS);
  ASSERT_TRUE(carried.has_value());
  EXPECT_NEAR(*carried, 6.0 - (1.2 * 12 * kFrameS), 1e-9);
}

TEST(FloorContactTrack, TooFewSamplesOrTooShortASpanGiveNoSpeed) {
  ContactTrack track(kWindowS, kMaxJump);
  for (int frame = 0; frame < 3; ++frame) track.add(frame * kFrameS, 5.0 - (0.1 * frame));
  EXPECT_FALSE(track.closing_speed().has_value());  // 3 samples
  ContactTrack quick(kWindowS, kMaxJump);
  for (int frame = 0; frame < 6; ++frame) quick.add(frame * 0.01, 5.0 - (0.01 * frame));
  EXPECT_FALSE(quick.closing_speed().has_value());  // 0.05 s of a 1 s window
}

// An approach at 1.1 m/s read in cell rows (0.27 m steps), with one far
// misread (7.56 m, 40 % beyond its neighbours, inside the jump test's reach)
// at the second sample. A least-squares line made 2.48 m/s of it, a TTC of
// 1.96 s at 4.86 m: an obstacle by the 2 s rule where there was none (as on
// floor_object_level-s1 of the tune side, where such fits said 0.6 s).
TEST(FloorContactTrack, OneMisreadDoesNotMakeASpeed) {
  ContactTrack track(kWindowS, kMaxJump);
  const double readings[] = {5.40, 7.56, 5.40, 5.40, 5.13, 5.13, 5.13, 4.86, 4.86, 4.86};
  double time_s = 0.0;
  for (const double reading : readings) {
    track.add(time_s, reading);
    time_s += kFrameS;
  }
  const std::optional<double> closing = track.closing_speed();
  ASSERT_TRUE(closing.has_value());
  EXPECT_NEAR(*closing, 1.1, 0.3);
  EXPECT_GT(4.86 / *closing, 2.0);
}

TEST(FloorContactTrack, AJumpStartsANewTrack) {
  ContactTrack track(kWindowS, kMaxJump);
  for (int frame = 0; frame < 8; ++frame) track.add(frame * kFrameS, 6.0 - (0.06 * frame));
  ASSERT_TRUE(track.closing_speed().has_value());
  track.add(8 * kFrameS, 2.0);  // another obstacle became the nearest
  EXPECT_FALSE(track.closing_speed().has_value());
  const std::optional<double> carried = track.carried_to(8 * kFrameS);
  ASSERT_TRUE(carried.has_value());
  EXPECT_DOUBLE_EQ(*carried, 2.0);
}

TEST(FloorContactTrack, AStandingDistanceClosesAtNothing) {
  ContactTrack track(kWindowS, kMaxJump);
  for (int frame = 0; frame < 10; ++frame) track.add(frame * kFrameS, 3.0);
  const std::optional<double> closing = track.closing_speed();
  ASSERT_TRUE(closing.has_value());
  EXPECT_DOUBLE_EQ(*closing, 0.0);
}

}  // namespace
