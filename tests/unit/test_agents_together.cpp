// The three real agents, loaded through the ABI from the build's plugin
// folder, on the paper's scenes: the agent meant for a scene must also be
// the most confident there, so "most confident wins" picks the right one.
#include <monocle/agent/agent_instance.hpp>
#include <monocle/decide/ranking_arbiter.hpp>
#include <monocle/ontology/ontology_bind.hpp>
#include <monocle/ontology/ontology_parse.hpp>
#include <monocle/plugin/plugin_catalog.hpp>
#include <monocle/schedule/sequential_scheduler.hpp>

#include "flow_scenes.hpp"
#include "surface_scenes.hpp"
#include "test_frame.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <map>
#include <numbers>

namespace {

using monocle::test::SceneFrame;

struct FrameOutcome {
  std::map<std::string, float> confidence;  // per agent, this frame
  std::map<std::string, bool> obstacle;
  monocle::Decision decision;
};

class AgentsTogether : public ::testing::Test {
 protected:
  void SetUp() override {
    ontology_ = monocle::parse_ontology(
        "version: 1\nagents:\n  optical_flow: {}\n  appearance_variation: {}\n  floor_detection: "
        "{}\n",
        "together.yaml");
    catalog_ = monocle::PluginCatalog::scan(MONOCLE_PLUGIN_DIR);
    monocle::bind_agents(ontology_, catalog_.schemas());
    for (const monocle::AgentSettings& settings : ontology_.agents) {
      agents_.push_back(std::make_unique<monocle::AgentInstance>(catalog_.find(settings.id),
                                                                 settings, space_, 5));
    }
    scheduler_ = monocle::make_sequential_scheduler(agents_);
  }

  // Runs every agent on every frame (full estimation each time) and decides;
  // with `camera`, every frame carries it (and the default danger rule).
  std::vector<FrameOutcome> run(const std::vector<cv::Mat>& images, double fps,
                                std::optional<float> pitch,
                                const monocle_camera* camera = nullptr) {
    std::vector<FrameOutcome> outcomes;
    std::vector<monocle::AgentFrameReport> reports;
    monocle::MostConfidentArbiter arbiter(0.05);
    for (size_t i = 0; i < images.size(); ++i) {
      const monocle::test::TestFrame test_frame(images[i], i, static_cast<double>(i) / fps, pitch);
      monocle_frame frame = test_frame.frame();
      frame.camera = camera;
      scheduler_->run_frame(frame, {}, reports);
      FrameOutcome outcome;
      for (const auto& report : reports) {
        EXPECT_TRUE(report.error.empty()) << report.agent_id << ": " << report.error;
        outcome.confidence[report.agent_id] = report.confidence();
        outcome.obstacle[report.agent_id] = report.result.obstacle != 0;
      }
      outcome.decision = arbiter.decide(i, reports);
      outcomes.push_back(outcome);
    }
    return outcomes;
  }

  static std::vector<cv::Mat> images_of(const std::vector<SceneFrame>& frames) {
    std::vector<cv::Mat> images;
    images.reserve(frames.size());
    for (const SceneFrame& frame : frames) images.push_back(frame.image);
    return images;
  }

  monocle::Ontology ontology_;
  monocle::PluginCatalog catalog_;
  monocle::MessageSpace space_;
  std::vector<std::unique_ptr<monocle::AgentInstance>> agents_;
  std::unique_ptr<monocle::Scheduler> scheduler_;
};

// A plain wall filling the view of a level camera 0.3 m high (60 degree
// field of view): the floor at the bottom row is 0.69 m ahead, so the wall
// is nearer than that. Without a camera appearance_variation could not
// know it is near (test_appearance_variation: proxy, confidence <= 0.3).
TEST_F(AgentsTogether, PlainWallCloseAheadIsAppearanceVariations) {
  monocle_camera camera{};
  camera.struct_size = sizeof(camera);
  camera.height_m = 0.3;
  camera.fx = 320.0 / std::tan(30.0 * std::numbers::pi / 180.0);
  camera.fy = camera.fx;
  camera.cx = 320.0;
  camera.cy = 240.0;
  const auto frames = monocle::test::plain_wall_sequence({640, 480}, 12, 30.0, 2.0, 7);
  const auto outcomes = run(images_of(frames), 30.0, 0.0F, &camera);
  for (size_t i = 2; i < outcomes.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    EXPECT_EQ(outcomes[i].decision.agent.value_or(""), "appearance_variation");
    EXPECT_TRUE(outcomes[i].decision.obstacle);
    EXPECT_GE(outcomes[i].confidence.at("appearance_variation"), 0.7F);
    EXPECT_LT(outcomes[i].confidence.at("optical_flow"), 0.3F);
    EXPECT_LT(outcomes[i].confidence.at("floor_detection"), 0.2F);
  }
}

TEST_F(AgentsTogether, TexturedObjectApproachingIsOpticalFlows) {
  monocle::test::ApproachSpec spec;
  spec.frame_size = {640, 480};
  spec.start_distance_m = 3.0;
  spec.speed_m_s = 1.0;
  spec.frames = 45;
  const auto frames = monocle::test::approach_sequence(spec);
  const auto outcomes = run(images_of(frames), spec.fps, 0.0F);
  int obstacle_frames_under_threshold = 0;
  int under_threshold = 0;
  for (size_t i = 2; i < outcomes.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    EXPECT_EQ(outcomes[i].decision.agent.value_or(""), "optical_flow");
    EXPECT_GE(outcomes[i].confidence.at("optical_flow"), 0.7F);
    if (frames[i].true_ttc_s < 1.8) {
      ++under_threshold;
      if (outcomes[i].decision.obstacle) ++obstacle_frames_under_threshold;
    }
    if (frames[i].true_ttc_s > 2.2) {
      EXPECT_FALSE(outcomes[i].decision.obstacle);
    }
  }
  ASSERT_GT(under_threshold, 5);
  EXPECT_EQ(obstacle_frames_under_threshold, under_threshold);
}

TEST_F(AgentsTogether, SidewaysPanIsNoObstacle) {
  const auto frames = monocle::test::pan_sequence({640, 480}, 30, 30.0, 6.0, 3);
  const auto outcomes = run(images_of(frames), 30.0, 0.0F);
  for (size_t i = 0; i < outcomes.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    EXPECT_FALSE(outcomes[i].decision.obstacle);
  }
}

TEST_F(AgentsTogether, FloorWithObjectIsFloorDetectionsAndPlainFloorIsClear) {
  for (const bool with_object : {true, false}) {
    SCOPED_TRACE(with_object ? "with object" : "plain floor");
    const auto scene =
        monocle::test::floor_from_above(-75.0, monocle::test::FloorStyle::kCarpet, with_object, 11);
    const std::vector<cv::Mat> images(8, scene.image);
    const auto outcomes = run(images, 30.0, -75.0F);
    for (size_t i = 1; i < outcomes.size(); ++i) {
      SCOPED_TRACE("frame " + std::to_string(i));
      EXPECT_EQ(outcomes[i].decision.agent.value_or(""), "floor_detection");
      EXPECT_EQ(outcomes[i].decision.obstacle, with_object);
      EXPECT_GE(outcomes[i].confidence.at("floor_detection"), 0.7F);
    }
  }
}

}  // namespace
