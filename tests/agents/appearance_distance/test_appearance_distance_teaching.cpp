// How appearance_distance takes its teachers' labels and when it speaks:
// nothing before min_samples; only confident teachers of its list; a label
// about frame N trains on frame N's appearance, not on the frame the agent
// is at when the label arrives.
#include "appearance_distance_agent.hpp"
#include "appearance_features.hpp"
#include "descriptor.hpp"
#include "settings.hpp"
#include "synthetic_views.hpp"

#include "default_params.hpp"
#include "test_frame.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

namespace {

using monocle::agents::appearance_distance::appearance_distance_descriptor;
using monocle::agents::appearance_distance::AppearanceDistanceAgent;
using monocle::agents::appearance_distance::AppearanceFeatures;
using monocle::agents::appearance_distance::read_settings;

void teach(AppearanceDistanceAgent& agent, const char* teacher, uint64_t frame, double confidence,
           std::optional<double> distance_m) {
  monocle_message message{};
  message.struct_size = sizeof(message);
  message.sender = teacher;
  message.performative = MONOCLE_INFORM;
  message.frame = frame;
  message.concept_name = "obstacle";
  message.value = confidence;
  agent.on_message(message);
  if (distance_m.has_value()) {
    message.concept_name = "distance";
    message.value = *distance_m;
    agent.on_message(message);
  }
}

struct Answer {
  float cheap = 0.0F;
  monocle_result result{};
};

Answer show(AppearanceDistanceAgent& agent, double distance_m, uint64_t sequence) {
  const monocle::test::TestFrame frame(monocle::test::box_view(distance_m), sequence,
                                       static_cast<double>(sequence) / 15.0, 0.0F);
  Answer answer;
  answer.cheap = agent.evaluate_confidence(frame.frame());
  answer.result.struct_size = sizeof(answer.result);
  monocle::sdk::Result writer(answer.result);
  agent.process(frame.frame(), writer);
  return answer;
}

// The distance of frame i of a to-and-fro walk between 0.6 and 4 m.
double walk_distance(int i) {
  return 0.6 + 3.4 * (0.5 + 0.5 * std::sin(i * 0.37));
}

TEST(AppearanceDistanceTeaching, SaysNothingBeforeMinSamples) {
  monocle::test::DefaultParams params(appearance_distance_descriptor());
  params.set("min_samples", 20);
  AppearanceDistanceAgent agent(monocle::sdk::Host(nullptr), params.params());
  int first_answer = -1;
  for (int i = 0; i < 60; ++i) {
    const Answer answer = show(agent, walk_distance(i), static_cast<uint64_t>(i));
    if (agent.model().size() < 20U) {
      SCOPED_TRACE("frame " + std::to_string(i));
      EXPECT_EQ(answer.cheap, 0.0F);
      EXPECT_EQ(answer.result.confidence, 0.0F);
      EXPECT_EQ(answer.result.has_distance, 0);
      EXPECT_EQ(answer.result.obstacle, 0);
    } else if (answer.result.has_distance != 0 && first_answer < 0) {
      first_answer = i;
    }
    teach(agent, "optical_flow", static_cast<uint64_t>(i), 0.9, walk_distance(i));
  }
  ASSERT_GE(first_answer, 20) << "a taught agent speaks, and not before min_samples";
  // Taught on this very walk, it is right about the next view it is shown.
  const Answer near = show(agent, 0.8, 1000);
  ASSERT_NE(near.result.has_distance, 0);
  EXPECT_GT(near.result.confidence, 0.05F);
  EXPECT_NEAR(near.result.distance_m, 0.8, 0.3);
  EXPECT_EQ(near.result.obstacle, 1) << "0.8 m is nearer than the default danger distance";
}

TEST(AppearanceDistanceTeaching, LearnsOnlyFromConfidentTeachersOfItsList) {
  const monocle::test::DefaultParams params(appearance_distance_descriptor());
  AppearanceDistanceAgent agent(monocle::sdk::Host(nullptr), params.params());
  for (int i = 0; i < 10; ++i) {
    (void)show(agent, walk_distance(i), static_cast<uint64_t>(i));
    teach(agent, "optical_flow", static_cast<uint64_t>(i), 0.59, walk_distance(i));  // unsure
    teach(agent, "edge_density", static_cast<uint64_t>(i), 0.9, walk_distance(i));   // not listed
    teach(agent, "appearance_distance", static_cast<uint64_t>(i), 0.9, walk_distance(i));  // self
    teach(agent, "floor_detection", static_cast<uint64_t>(i), 0.9, std::nullopt);  // no distance
  }
  (void)show(agent, 1.0, 10);
  EXPECT_EQ(agent.model().size(), 0U);
  teach(agent, "floor_detection", 10, 0.6, 1.0);
  (void)show(agent, 1.0, 11);
  EXPECT_EQ(agent.model().size(), 1U) << "a listed teacher at teacher_confidence teaches";
}

TEST(AppearanceDistanceTeaching, ALabelTrainsOnTheFrameItIsAbout) {
  const monocle::test::DefaultParams params(appearance_distance_descriptor());
  AppearanceDistanceAgent agent(monocle::sdk::Host(nullptr), params.params());
  (void)show(agent, 0.7, 5);  // frame 5: a near box
  (void)show(agent, 3.5, 6);  // frame 6: a far one, before frame 5's label arrives
  teach(agent, "optical_flow", 5, 0.9, 0.7);
  (void)show(agent, 3.5, 7);
  ASSERT_EQ(agent.model().size(), 1U);

  AppearanceFeatures features(read_settings(params.params()).features);
  const monocle::test::TestFrame frame5(monocle::test::box_view(0.7), 5, 5 / 15.0, 0.0F);
  const auto expected = features.compute(frame5.frame());
  ASSERT_TRUE(expected.has_value());
  EXPECT_EQ(agent.model().snapshot().exemplars.front().features, *expected);
  EXPECT_NEAR(std::exp(agent.model().snapshot().exemplars.front().log_distance), 0.7, 1e-5);
}

TEST(AppearanceDistanceTeaching, TwoTeachersOnOneFrameTeachOnceTheMoreConfident) {
  const monocle::test::DefaultParams params(appearance_distance_descriptor());
  AppearanceDistanceAgent agent(monocle::sdk::Host(nullptr), params.params());
  (void)show(agent, 1.5, 0);
  teach(agent, "optical_flow", 0, 0.7, 2.0);
  teach(agent, "floor_detection", 0, 0.9, 1.5);
  (void)show(agent, 1.5, 1);
  ASSERT_EQ(agent.model().size(), 1U);
  EXPECT_NEAR(std::exp(agent.model().snapshot().exemplars.front().log_distance), 1.5, 1e-5);
}

}  // namespace
