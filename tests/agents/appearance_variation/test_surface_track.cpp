// The plain surface's track over frames (surface_track.hpp): closing speed
// and TTC from the feet seen, dead reckoning once the foot leaves the view,
// a single stray foot gated, a lasting change taken, TTC from growth alone.
#include "surface_track.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

namespace av = monocle::agents::appearance_variation;

constexpr double kFrame = 0.1;  // 10 frames a second
constexpr double kSpeed = 1.0;  // m/s towards the surface

av::SurfaceObservation foot_at(double distance_m) {
  av::SurfaceObservation observation;
  observation.contact_distance_m = distance_m;
  return observation;
}

// Feeds feet closing in at kSpeed from `start` for `frames` frames.
av::SurfaceEstimate approach(av::SurfaceTrack& track, double start, int frames) {
  av::SurfaceEstimate estimate;
  for (int i = 0; i < frames; ++i) {
    estimate = track.observe(i * kFrame, foot_at(start - kSpeed * i * kFrame));
  }
  return estimate;
}

TEST(SurfaceTrack, FeetClosingInGiveSpeedAndTtc) {
  av::SurfaceTrack track(1.5, 3.0);
  const av::SurfaceEstimate estimate = approach(track, 5.0, 10);
  EXPECT_EQ(estimate.source, av::EstimateSource::kContact);
  EXPECT_NEAR(estimate.closing_speed_mps, kSpeed, 0.01);
  ASSERT_TRUE(estimate.ttc_s.has_value());
  EXPECT_NEAR(*estimate.ttc_s, 4.1, 0.05);
}

TEST(SurfaceTrack, FootOutOfViewIsCarriedForward) {
  av::SurfaceTrack track(1.5, 3.0);
  (void)approach(track, 5.0, 10);  // last foot 4.1 m at t = 0.9 s
  const av::SurfaceEstimate estimate = track.observe(1.9, av::SurfaceObservation{});
  EXPECT_EQ(estimate.source, av::EstimateSource::kExtrapolated);
  ASSERT_TRUE(estimate.distance_m.has_value());
  EXPECT_NEAR(*estimate.distance_m, 3.1, 0.05);
  // Past carry_forward_s nothing is known any more.
  EXPECT_EQ(track.observe(4.0, av::SurfaceObservation{}).source, av::EstimateSource::kNone);
}

TEST(SurfaceTrack, OneStrayFootIsGatedALastingChangeIsTaken) {
  av::SurfaceTrack track(1.5, 3.0);
  (void)approach(track, 5.0, 10);
  // A patch of floor merged for a frame: the foot jumps to 1.9 m.
  const av::SurfaceEstimate stray = track.observe(1.0, foot_at(1.9));
  EXPECT_EQ(stray.source, av::EstimateSource::kExtrapolated);
  EXPECT_NEAR(stray.distance_m.value_or(0.0), 4.0, 0.05);
  EXPECT_NEAR(track.observe(1.1, foot_at(3.9)).distance_m.value_or(0.0), 3.9, 1e-9);
  // A new surface that stays: taken on its third frame.
  EXPECT_EQ(track.observe(1.2, foot_at(1.5)).source, av::EstimateSource::kExtrapolated);
  EXPECT_EQ(track.observe(1.3, foot_at(1.5)).source, av::EstimateSource::kExtrapolated);
  const av::SurfaceEstimate taken = track.observe(1.4, foot_at(1.5));
  EXPECT_EQ(taken.source, av::EstimateSource::kContact);
  EXPECT_NEAR(taken.distance_m.value_or(0.0), 1.5, 1e-9);
}

TEST(SurfaceTrack, FootAtTheHorizonIsFarWithoutTtc) {
  av::SurfaceTrack track(1.5, 3.0);
  const av::SurfaceEstimate estimate =
      track.observe(0.0, foot_at(std::numeric_limits<double>::infinity()));
  EXPECT_EQ(estimate.source, av::EstimateSource::kContact);
  EXPECT_TRUE(std::isinf(estimate.distance_m.value_or(0.0)));
  EXPECT_FALSE(estimate.ttc_s.has_value());
}

// A surface seen whole, never its foot: its size s grows as 1 / distance,
// so d ln s / dt = v / d and TTC = 1 / that.
TEST(SurfaceTrack, GrowthAloneGivesTtc) {
  av::SurfaceTrack track(1.5, 3.0);
  av::SurfaceEstimate estimate;
  for (int i = 0; i < 10; ++i) {
    av::SurfaceObservation observation;
    observation.size_px = 100.0 / (4.0 - kSpeed * i * kFrame);
    estimate = track.observe(i * kFrame, observation);
  }
  EXPECT_EQ(estimate.source, av::EstimateSource::kGrowth);
  EXPECT_FALSE(estimate.distance_m.has_value());
  ASSERT_TRUE(estimate.ttc_s.has_value());
  // The Theil-Sen slope of ln s over the window, about its middle.
  EXPECT_NEAR(*estimate.ttc_s, 3.55, 0.2);
}

}  // namespace
