// The latest value of a live input and its timeout, on a clock the test
// moves (hardware/live_value.hpp, inputs/latest_value.hpp): each frame takes
// the newest sample with its age; past the timeout the value is unknown;
// silence and return are logged once each, however many frames pass, and
// malformed samples are dropped and counted, never taken; so are samples
// delivered after a newer one.
#include <monocle/hardware/frame_source.hpp>
#include <monocle/hardware/live_value.hpp>
#include <monocle/inputs/latest_value.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <memory>

namespace {

using monocle::InputAge;
using monocle::InputFreshness;
using monocle::LatestValue;
using monocle::LiveInput;
using monocle::Orientation;
using monocle::SteadyClock;
using std::chrono::milliseconds;

const SteadyClock::time_point kStart = SteadyClock::time_point() + std::chrono::hours(1);
constexpr milliseconds kTimeout{500};

TEST(InputFreshness, AValueWithinTheTimeoutHasItsAgeAnOlderOneIsUnknown) {
  InputFreshness freshness("--imu test", "the camera orientation", kTimeout);
  const SteadyClock::time_point received = kStart;
  EXPECT_NEAR(*freshness.age_s(received, kStart + milliseconds(20)), 0.020, 1e-9);
  EXPECT_NEAR(*freshness.age_s(received, kStart + milliseconds(500)), 0.500, 1e-9);
  EXPECT_FALSE(freshness.age_s(received, kStart + milliseconds(501)).has_value());
  // Stamped after the frame's clock was read: new, not negative.
  EXPECT_EQ(*freshness.age_s(kStart + milliseconds(600), kStart + milliseconds(599)), 0.0);
}

TEST(InputFreshness, SilenceAndReturnAreLoggedOnceEachNotPerFrame) {
  InputFreshness freshness("--imu test", "the camera orientation", kTimeout);
  SteadyClock::time_point now = kStart;
  SteadyClock::time_point last_sample = kStart;
  // Three seconds of samples every 50 ms, a frame every 66 ms: no line.
  for (; now < kStart + std::chrono::seconds(3); now += milliseconds(66)) {
    last_sample = now - milliseconds((now - kStart).count() % 50);
    ASSERT_TRUE(freshness.age_s(last_sample, now).has_value());
  }
  EXPECT_EQ(freshness.warnings(), 0U);
  // Ten seconds of silence: one line.
  int unknown = 0;
  for (const SteadyClock::time_point end = now + std::chrono::seconds(10); now < end;
       now += milliseconds(66)) {
    if (!freshness.age_s(last_sample, now).has_value()) ++unknown;
  }
  EXPECT_GT(unknown, 140);
  EXPECT_EQ(freshness.warnings(), 1U);
  // Back: one more line.
  for (int frame = 0; frame < 100; ++frame, now += milliseconds(66)) {
    ASSERT_TRUE(freshness.age_s(now - milliseconds(10), now).has_value());
  }
  EXPECT_EQ(freshness.warnings(), 2U);
}

TEST(InputFreshness, NothingYetIsUnknownAndWarnedAboutOnceAfterTheTimeout) {
  InputFreshness freshness("--imu test", "the camera orientation", kTimeout);
  EXPECT_FALSE(freshness.age_s(std::nullopt, kStart).has_value());
  EXPECT_FALSE(freshness.age_s(std::nullopt, kStart + milliseconds(400)).has_value());
  EXPECT_EQ(freshness.warnings(), 0U);  // the input has the timeout to start
  for (int frame = 0; frame < 100; ++frame) {
    EXPECT_FALSE(freshness.age_s(std::nullopt, kStart + milliseconds(600 + 66 * frame)));
  }
  EXPECT_EQ(freshness.warnings(), 1U);
}

TEST(InputFreshness, AFlappingInputLogsAtMostALineEveryTwoSecondsAndCatchesUp) {
  InputFreshness freshness("--imu test", "the camera orientation", kTimeout);
  SteadyClock::time_point now = kStart;
  // A sample every 600 ms (timeout 500): known and unknown in turn, 10 s.
  SteadyClock::time_point sample = kStart;
  for (; now < kStart + std::chrono::seconds(10); now += milliseconds(50)) {
    if (now - sample >= milliseconds(600)) sample = now;
    (void)freshness.age_s(sample, now);
  }
  EXPECT_LE(freshness.warnings(), 6U);  // one at most every 2 s
  EXPECT_GE(freshness.warnings(), 2U);
  // Steady again: the log's last word is that it is known.
  const uint64_t before = freshness.warnings();
  for (int frame = 0; frame < 100; ++frame, now += milliseconds(50)) {
    ASSERT_TRUE(freshness.age_s(now, now).has_value());
  }
  EXPECT_LE(freshness.warnings(), before + 1);
  const uint64_t settled = freshness.warnings();
  for (int frame = 0; frame < 100; ++frame, now += milliseconds(50)) {
    (void)freshness.age_s(now, now);
  }
  EXPECT_EQ(freshness.warnings(), settled);
}

TEST(LatestValue, KeepsTheNewestSampleWithWhenItArrived) {
  LatestValue<Orientation> value("--imu test");
  EXPECT_FALSE(value.latest().has_value());
  value.offer(R"({"t": 1.0, "pitch_deg": -10})", kStart);
  value.offer(R"({"t": 1.1, "pitch_deg": -12, "roll_deg": 2})", kStart + milliseconds(50));
  const std::optional<monocle::Timed<Orientation>> latest = value.latest();
  ASSERT_TRUE(latest.has_value());
  EXPECT_FLOAT_EQ(latest->value.pitch_deg, -12.0F);
  EXPECT_FLOAT_EQ(latest->value.roll_deg, 2.0F);
  EXPECT_DOUBLE_EQ(latest->sender_t, 1.1);
  EXPECT_EQ(latest->received_at, kStart + milliseconds(50));
  EXPECT_EQ(value.received(), 2U);
  EXPECT_EQ(value.malformed(), 0U);
}

TEST(LatestValue, DropsAndCountsMalformedSamplesKeepingTheLastGoodOne) {
  LatestValue<double> value("--odometry test");
  value.offer(R"({"t": 1.0, "speed_mps": 0.5})", kStart);
  for (const char* bad : {"", "garbage", R"({"t": 2})", R"({"t": 2, "speed_mps": "x"})",
                          R"({"t": 2, "speed_mps": 1e9})", "\xff\xfe"}) {
    value.offer(bad, kStart + milliseconds(10));
  }
  EXPECT_EQ(value.malformed(), 6U);
  EXPECT_EQ(value.received(), 1U);
  EXPECT_DOUBLE_EQ(value.latest()->value, 0.5);
  EXPECT_EQ(value.latest()->received_at, kStart);
}

TEST(LatestValue, DropsASampleDeliveredAfterANewerOneAndCountsIt) {
  // UDP delivered t 2.0 before t 1.9: the older reading must not replace the newer.
  LatestValue<double> value("--odometry test");
  value.offer(R"({"t": 2.0, "speed_mps": 0.8})", kStart);
  value.offer(R"({"t": 1.9, "speed_mps": 0.3})", kStart + milliseconds(5));
  EXPECT_DOUBLE_EQ(value.latest()->value, 0.8);
  EXPECT_EQ(value.latest()->received_at, kStart);
  EXPECT_EQ(value.out_of_order(), 1U);
  EXPECT_EQ(value.received(), 1U);
  EXPECT_EQ(value.malformed(), 0U);
  // The same time again is not older: taken (a sender at a coarse clock).
  value.offer(R"({"t": 2.0, "speed_mps": 0.9})", kStart + milliseconds(10));
  EXPECT_DOUBLE_EQ(value.latest()->value, 0.9);
  value.offer(R"({"t": 2.1, "speed_mps": 1.0})", kStart + milliseconds(60));
  EXPECT_DOUBLE_EQ(value.latest()->value, 1.0);
  EXPECT_EQ(value.received(), 3U);
  EXPECT_EQ(value.out_of_order(), 1U);
}

TEST(LatestValue, ASenderWhoseTimeStartsAgainIsTakenNotDroppedForever) {
  // A restarted sender counts t from 0 again: more than 1 s back is a new
  // start, and every sample after it is taken.
  LatestValue<Orientation> value("--imu test");
  value.offer(R"({"t": 500.0, "pitch_deg": -10})", kStart);
  value.offer(R"({"t": 0.05, "pitch_deg": -20})", kStart + milliseconds(100));
  value.offer(R"({"t": 0.10, "pitch_deg": -21})", kStart + milliseconds(150));
  EXPECT_FLOAT_EQ(value.latest()->value.pitch_deg, -21.0F);
  EXPECT_EQ(value.received(), 3U);
  EXPECT_EQ(value.out_of_order(), 0U);
}

TEST(LiveInput, AFrameTakesTheFreshValueWithItsAgeOrNothing) {
  auto value = std::make_shared<LatestValue<Orientation>>("--imu test");
  LiveInput<Orientation> input(value, "the camera orientation", kTimeout);
  InputAge age;
  EXPECT_FALSE(input.read(kStart, age).has_value());
  EXPECT_TRUE(age.live);
  EXPECT_FALSE(age.age_s.has_value());
  value->offer(R"({"t": 5, "pitch_deg": -30})", kStart + milliseconds(100));
  const std::optional<Orientation> taken = input.read(kStart + milliseconds(130), age);
  ASSERT_TRUE(taken.has_value());
  EXPECT_FLOAT_EQ(taken->pitch_deg, -30.0F);
  EXPECT_NEAR(*age.age_s, 0.030, 1e-9);
  EXPECT_FALSE(input.read(kStart + milliseconds(700), age).has_value());
  EXPECT_FALSE(age.age_s.has_value());
}

}  // namespace
