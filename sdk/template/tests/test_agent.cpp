// {{ClassName}} on generated frames, called through the SDK as the plugin's
// adapter calls it: what it answers, and that its confidence keeps the rule
// of docs/abi.md (0.5 a coin toss, higher the surer, no answer under 0.05).
#include "agent.hpp"
#include "scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {{name}}::test {
namespace {

struct Answer {
  bool obstacle = false;
  float confidence = 0.0F;
  monocle_result raw{};
};

Answer run_once(const TestFrame& scene) {
  const std::vector<monocle_param_value> values = default_values(kDescriptor);
  // No host services here: Host(nullptr) drops logs and posts nothing.
  {{ClassName}} agent(monocle::sdk::Host(nullptr),
                      monocle::sdk::Params(values.data(), static_cast<uint32_t>(values.size())));
  Answer answer;
  answer.raw.struct_size = sizeof(answer.raw);
  monocle::sdk::Result result(answer.raw);
  const float cheap = agent.evaluate_confidence(scene.frame());
  EXPECT_GE(cheap, 0.0F);
  EXPECT_LE(cheap, 1.0F);
  agent.process(scene.frame(), result);
  answer.obstacle = answer.raw.obstacle != 0;
  answer.confidence = answer.raw.confidence;
  return answer;
}

TEST({{ClassName}}, BoxNearTheBottomIsAnObstacle) {
  const Answer answer = run_once(TestFrame(floor_scene(150, 200)));
  EXPECT_TRUE(answer.obstacle);
  EXPECT_GT(answer.confidence, 0.7F);  // far from the threshold, plain floor
  ASSERT_EQ(answer.raw.has_region, 1);
  EXPECT_NEAR(answer.raw.region.y, 200, 2);
}

TEST({{ClassName}}, PlainFloorIsClear) {
  const Answer answer = run_once(TestFrame(floor_scene()));
  EXPECT_FALSE(answer.obstacle);
  EXPECT_GT(answer.confidence, 0.5F);
  EXPECT_LT(answer.confidence, 0.9F);  // a floor-coloured object would look the same
}

TEST({{ClassName}}, TexturedFloorGivesNoAnswer) {
  const TestFrame scene(textured_scene());
  EXPECT_LT(run_once(scene).confidence, 0.05F);
}

TEST({{ClassName}}, WithACameraTheContactRowIsADistance) {
  // Looking 20 degrees down: the box's foot at row 200 is
  // 1 m / tan(20 deg + atan((200.5 - 120) / fy)) away, nearer than 1.5 m.
  const monocle_camera camera = test_camera();
  const Answer near = run_once(TestFrame(floor_scene(150, 200), camera, -20.0F));
  const double expected =
      1.0 / std::tan(20.0 * std::numbers::pi / 180.0 + std::atan((200.5 - 120.0) / camera.fy));
  ASSERT_EQ(near.raw.has_distance, 1);
  EXPECT_NEAR(near.raw.distance_m, expected, 0.05 * expected);
  EXPECT_TRUE(near.obstacle);

  // The same box further up the image is further away: clear.
  const Answer far = run_once(TestFrame(floor_scene(60, 100), camera, -20.0F));
  ASSERT_EQ(far.raw.has_distance, 1);
  EXPECT_GT(far.raw.distance_m, 3.0);
  EXPECT_FALSE(far.obstacle);
}

TEST({{ClassName}}, ConfidenceRisesWithTheMargin) {
  // Without a camera the threshold is near_share (0.35) of the image height:
  // a foot just below it is a closer call than one at the bottom strip.
  const float close_call = run_once(TestFrame(floor_scene(100, 160))).confidence;
  const float clear_cut = run_once(TestFrame(floor_scene(150, 212))).confidence;
  EXPECT_GE(close_call, 0.5F);
  EXPECT_GT(clear_cut, close_call);
}

}  // namespace
}  // namespace {{name}}::test
