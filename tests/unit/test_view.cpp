// The pictures of a decision (core/view): what a view takes from a frame
// record, the overlay's shape, its history, and the writer's checks.
#include <monocle/base/diagnostics.hpp>
#include <monocle/view/decision_view.hpp>
#include <monocle/view/drawing.hpp>
#include <monocle/view/overlay.hpp>
#include <monocle/view/palette.hpp>

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>

namespace {

using monocle::AgentFrameReport;
using monocle::ConfidenceHistory;
using monocle::DecisionView;
using monocle::FrameRecord;

void add_value(monocle_result& result, const char* name, double value) {
  monocle_named_value& named = result.values[result.value_count++];
  std::strncpy(named.name, name, MONOCLE_VALUE_NAME_SIZE - 1);
  named.value = value;
}

AgentFrameReport report(const std::string& id, float confidence) {
  AgentFrameReport agent;
  agent.agent_id = id;
  agent.evaluated = true;
  agent.gate_confidence = confidence;
  agent.ran = true;
  agent.has_result = true;
  agent.result.confidence = confidence;
  return agent;
}

// optical_flow chosen with a region and a focus of expansion; floor_detection
// with a distance, not chosen.
FrameRecord record() {
  FrameRecord frame;
  frame.frame = 7;
  frame.t = 0.5;
  AgentFrameReport flow = report("optical_flow", 0.8F);
  flow.result.obstacle = 1;
  flow.result.has_region = 1;
  flow.result.region = {10, 20, 30, 40};
  add_value(flow.result, "tracked", 50.0);
  add_value(flow.result, "foe_x", 60.5);
  add_value(flow.result, "foe_y", 45.0);
  AgentFrameReport floor = report("floor_detection", 0.3F);
  floor.result.has_distance = 1;
  floor.result.distance_m = 1.5;
  floor.result.free_space_count = 2;
  floor.result.free_space_m[0] = 1.5F;
  floor.result.free_space_m[1] = std::numeric_limits<float>::infinity();
  frame.agents = {flow, floor};
  frame.decision.known = true;
  frame.decision.obstacle = true;
  frame.decision.agent = "optical_flow";
  frame.decision.confidence = 0.8F;
  frame.decision.ttc_s = 1.25;
  return frame;
}

TEST(DecisionView, TakesRegionsTheFocusOfExpansionAndTheChosenDistance) {
  const DecisionView view = monocle::decision_view_of(record());
  EXPECT_EQ(view.frame, 7U);
  EXPECT_TRUE(view.obstacle);
  EXPECT_EQ(view.agent, "optical_flow");
  EXPECT_EQ(view.ttc_s, 1.25);
  EXPECT_FALSE(view.distance_m.has_value()) << "floor_detection's distance is not the decision's";
  ASSERT_EQ(view.agents.size(), 2U);
  EXPECT_EQ(view.agents[0].id, "optical_flow");
  EXPECT_EQ(view.agents[0].region, cv::Rect(10, 20, 30, 40));
  ASSERT_TRUE(view.agents[0].focus_of_expansion.has_value());
  EXPECT_DOUBLE_EQ(view.agents[0].focus_of_expansion->x, 60.5);
  EXPECT_DOUBLE_EQ(view.agents[0].focus_of_expansion->y, 45.0);
  EXPECT_FALSE(view.agents[1].region.has_value());
  EXPECT_FALSE(view.agents[1].focus_of_expansion.has_value());

  EXPECT_TRUE(view.agents[0].free_space_m.empty());
  ASSERT_EQ(view.agents[1].free_space_m.size(), 2U);
  EXPECT_FLOAT_EQ(view.agents[1].free_space_m[0], 1.5F);

  // The distance shown is the decision's (the arbiter copies the chosen
  // result's typed distance into it).
  FrameRecord floor_chosen = record();
  floor_chosen.decision.agent = "floor_detection";
  floor_chosen.decision.distance_m = 1.5;
  EXPECT_EQ(monocle::decision_view_of(floor_chosen).distance_m, 1.5);
  EXPECT_TRUE(monocle::decision_view_of(floor_chosen).known);

  // A typed focus of expansion wins over the foe_x/foe_y values.
  FrameRecord typed = record();
  typed.agents[0].result.has_foe = 1;
  typed.agents[0].result.foe_x = 12.0F;
  typed.agents[0].result.foe_y = 34.0F;
  EXPECT_DOUBLE_EQ(monocle::decision_view_of(typed).agents[0].focus_of_expansion->x, 12.0);
}

TEST(DecisionView, UnknownDecisionIsShownAsUnknown) {
  FrameRecord unknown = record();
  unknown.decision = monocle::Decision{};
  const DecisionView view = monocle::decision_view_of(unknown);
  EXPECT_FALSE(view.known);
  EXPECT_FALSE(view.obstacle);
  cv::Mat image(120, 160, CV_8UC3, cv::Scalar::all(0));
  monocle::draw_decision_banner(image, view, 1.0);
  // The word is drawn in grey, neither the obstacle red nor the clear green.
  const cv::Mat banner = image(cv::Rect(0, 16, 60, 18));
  cv::Mat red;
  cv::Mat green;
  cv::inRange(banner, monocle::kObstacleRed, monocle::kObstacleRed, red);
  cv::inRange(banner, monocle::kClearGreen, monocle::kClearGreen, green);
  EXPECT_EQ(cv::countNonZero(red), 0);
  EXPECT_EQ(cv::countNonZero(green), 0);
  cv::Mat grey;
  cv::inRange(banner, monocle::kUnknownGray, monocle::kUnknownGray, grey);
  EXPECT_GT(cv::countNonZero(grey), 0);
}

TEST(Overlay, DrawsOnACopyWithAPanelBelowInEvenSizes) {
  const cv::Mat gray(121, 161, CV_8UC1, cv::Scalar::all(90));
  const cv::Mat before = gray.clone();
  const DecisionView view = monocle::decision_view_of(record());
  ConfidenceHistory history(monocle::overlay_history_frames(15.0));
  history.add(view);
  cv::Mat out;
  monocle::draw_overlay(gray, view, history, 5.0, out);
  EXPECT_EQ(out.type(), CV_8UC3);
  EXPECT_EQ(out.cols, 162);
  EXPECT_GT(out.rows, 121);
  EXPECT_EQ(out.rows % 2, 0);
  EXPECT_EQ(cv::countNonZero(gray != before), 0) << "the source frame must stay untouched";
  // The chosen agent's region is drawn in its colour.
  const cv::Vec3b edge = out.at<cv::Vec3b>(40, 10);
  const cv::Scalar colour = monocle::agent_colour(0);
  EXPECT_EQ(edge, cv::Vec3b(static_cast<uchar>(colour[0]), static_cast<uchar>(colour[1]),
                            static_cast<uchar>(colour[2])));
}

TEST(Overlay, HistoryKeepsTheLastFramesOnly) {
  EXPECT_EQ(monocle::overlay_history_frames(15.0), 75U);  // five seconds
  EXPECT_EQ(monocle::overlay_history_frames(0.0), 150U);  // unknown rate: 30 fps assumed
  ConfidenceHistory history(3);
  DecisionView view = monocle::decision_view_of(record());
  for (int i = 0; i < 5; ++i) {
    view.obstacle = i % 2 == 0;
    history.add(view);
  }
  ASSERT_EQ(history.entries().size(), 3U);
  EXPECT_TRUE(history.entries().back().obstacle);
  EXPECT_EQ(history.entries().back().chosen, 0);
  EXPECT_DOUBLE_EQ(history.entries().back().confidence.at(1), 0.3F);
}

TEST(Overlay, SlotAxisMatchesThePlotsArithmetic) {
  const monocle::SlotAxis axis{cv::Rect(52, 34, 618, 236), 150};
  EXPECT_EQ(axis.x(0), 52);
  EXPECT_EQ(axis.x(150), 52 + 618);
  EXPECT_EQ(axis.y(0.0), 270);
  EXPECT_EQ(axis.y(1.0), 34);
  EXPECT_EQ(axis.y(2.0), 34);  // clamped
}

TEST(OverlayVideo, RefusesOtherContainersNamingTheFile) {
  try {
    monocle::OverlayVideo video("/tmp/overlay.mkv", 15.0);
    FAIL() << "an .mkv was accepted";
  } catch (const monocle::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("/tmp/overlay.mkv"), std::string::npos)
        << error.what();
  }
}

}  // namespace
