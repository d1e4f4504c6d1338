// Confidence against outcome (tools/eval/calibration): the Brier score and
// the expected calibration error of an agent's confidence, over the frames it
// answered afresh where the labels define an answer.
#include <monocle/eval/calibration.hpp>

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

namespace {

using monocle::AgentTrace;
using monocle::FrameLabel;
using monocle::FrameTrace;

FrameTrace frame_with(uint64_t index, double confidence, bool obstacle, bool ran = true) {
  FrameTrace frame;
  frame.frame = index;
  AgentTrace agent;
  agent.confidence = confidence;
  agent.ran = ran;
  agent.obstacle = obstacle;
  frame.agents["flow"] = agent;
  return frame;
}

std::vector<FrameLabel> obstacles(size_t count) {
  std::vector<FrameLabel> labels(count);
  for (FrameLabel& label : labels) label.obstacle = true;
  return labels;
}

TEST(EvalCalibration, AnAgentRightAsOftenAsItSaysIsCalibrated) {
  // Nine right and one wrong answer, each at 0.9: it means what it says.
  std::vector<FrameTrace> trace;
  for (uint64_t i = 0; i < 10; ++i) trace.push_back(frame_with(i, 0.9, i != 3));
  const auto metrics = monocle::calibration_of(obstacles(10), trace, "flow");
  EXPECT_EQ(metrics.samples(), 10U);
  EXPECT_NEAR(*metrics.expected_calibration_error(), 0.0, 1e-12);
  EXPECT_NEAR(*metrics.brier(), (9 * 0.01 + 0.81) / 10.0, 1e-12);
}

TEST(EvalCalibration, AConfidentAgentThatIsAlwaysWrongIsFarOff) {
  std::vector<FrameTrace> trace;
  for (uint64_t i = 0; i < 4; ++i) trace.push_back(frame_with(i, 0.9, false));
  const auto metrics = monocle::calibration_of(obstacles(4), trace, "flow");
  EXPECT_NEAR(*metrics.expected_calibration_error(), 0.9, 1e-12);
  EXPECT_NEAR(*metrics.brier(), 0.81, 1e-12);
}

TEST(EvalCalibration, CarriedUnlabelledNoEstimateAndOtherAgentsFramesDoNotCount) {
  std::vector<FrameLabel> labels = obstacles(4);
  labels[2].obstacle.reset();  // unlabelled
  labels.push_back(FrameLabel{true, std::nullopt, std::nullopt});
  const std::vector<FrameTrace> trace{frame_with(0, 0.8, true), frame_with(1, 0.8, true, false),
                                      frame_with(2, 0.8, true), frame_with(3, 0.2, true),
                                      frame_with(4, 0.0, false)};  // "cannot tell yet"
  const auto metrics = monocle::calibration_of(labels, trace, "flow");
  EXPECT_EQ(metrics.samples(), 2U);
  EXPECT_FALSE(monocle::calibration_of(labels, trace, "floor").brier().has_value());
  // Pooling adds the bins: the same two answers twice.
  monocle::CalibrationMetrics pooled = metrics;
  pooled.add(metrics);
  EXPECT_EQ(pooled.samples(), 4U);
  EXPECT_NEAR(*pooled.brier(), *metrics.brier(), 1e-12);
}

}  // namespace
