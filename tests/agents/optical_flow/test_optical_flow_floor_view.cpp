// Looking down at the floor, flow sees the floor pass by, not an obstacle
// ahead: optical_flow must give way to the floor agent there, and only there.
#include "flow_harness.hpp"

#include <gtest/gtest.h>

namespace {

float confidence_at_pitch(std::optional<float> pitch_deg) {
  const auto frames = monocle::test::pan_sequence({320, 240}, 4, 30.0, 2.0, 5);
  const monocle::sdk::Host host(nullptr);
  const monocle::test::FlowParams params;
  monocle::agents::optical_flow::OpticalFlowAgent agent(host, params.params());
  const monocle::test::TestFrame frame(frames[0].image, 0, 0.0, pitch_deg);
  return agent.evaluate_confidence(frame.frame());
}

TEST(OpticalFlowFloorView, LevelOrUnknownPitchKeepsTextureConfidence) {
  EXPECT_GE(confidence_at_pitch(std::nullopt), 0.7F);
  EXPECT_GE(confidence_at_pitch(0.0F), 0.7F);
  EXPECT_GE(confidence_at_pitch(-15.0F), 0.7F);
}

TEST(OpticalFlowFloorView, ConfidenceFallsAsTheCameraPitchesDown) {
  const float at_30 = confidence_at_pitch(-30.0F);
  EXPECT_LT(at_30, confidence_at_pitch(-15.0F));
  EXPECT_GT(at_30, confidence_at_pitch(-40.0F));
  EXPECT_NEAR(confidence_at_pitch(-60.0F), 0.0F, 1e-4);  // confidence_floor
  EXPECT_NEAR(confidence_at_pitch(-90.0F), 0.0F, 1e-4);
}

}  // namespace
