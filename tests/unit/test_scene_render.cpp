// The synthetic suite's ground truth agrees with its geometry and its stated
// danger rule, every seed draws its own camera, the camera sidecar and the
// manifests are written as documented, and the renderer is deterministic.
#include "host_process.hpp"

#include <monocle/scenegen/scenarios.hpp>
#include <monocle/scenegen/sequence.hpp>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace {

using namespace monocle::scene;
using monocle::test::TempDir;
namespace fs = std::filesystem;

// A copy: the suites the tests draw are temporaries.
Scenario find(const std::vector<Scenario>& suite, const std::string& name) {
  const auto it =
      std::find_if(suite.begin(), suite.end(), [&](const Scenario& s) { return s.name == name; });
  if (it == suite.end()) {
    ADD_FAILURE() << "no scenario " << name;
    return {};
  }
  return *it;
}

// Labels only (no sensor nuisances, no motion blur): what the tests check.
FrameTruth truth_at(const Scenario& s, int frame) {
  const double t = frame / s.fps;
  return truth_of(s, render(s.scene, s.camera, pose_at(s.path, t)), t);
}

// The camera's speed along its optical axis at t (what the labels' TTC uses).
double closing_speed(const Scenario& s, double t) {
  const Pose now = pose_at(s.path, t);
  const Pose later = pose_at(s.path, t + 1e-3);
  return (later.position - now.position).dot(forward_of(now)) / 1e-3;
}

bool rule_says_obstacle(const ObstacleRule& rule, double distance, double ttc) {
  return distance < rule.danger_distance_m || (rule.danger_ttc_s && ttc < *rule.danger_ttc_s);
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(SceneRender, PlainWallDistanceShrinksAtTheWalkingSpeed) {
  for (const uint32_t seed : {1U, 2U}) {
    const Scenario wall = find(standard_scenarios(seed), "plain_wall_approach");
    const double speed = wall.speed_mps;
    EXPECT_NEAR(pose_at(wall.path, 1.0).position[2] - pose_at(wall.path, 0.0).position[2], speed,
                1e-9);
    const double start = *truth_at(wall, 0).distance_m;
    int obstacle_frames = 0;
    for (int frame = 0; frame < wall.frames; frame += 4) {
      const double t = frame / wall.fps;
      const FrameTruth truth = truth_at(wall, frame);
      ASSERT_TRUE(truth.distance_m.has_value());
      const double travelled = pose_at(wall.path, t).position[2];
      EXPECT_NEAR(*truth.distance_m, start - travelled, 1e-3) << "frame " << frame;
      const double closing = closing_speed(wall, t);
      if (closing > 0.0) {
        EXPECT_NEAR(closing, speed, 1e-6);
        EXPECT_NEAR(*truth.ttc_s, *truth.distance_m / speed, 1e-3);
      } else {
        EXPECT_TRUE(std::isinf(*truth.ttc_s)) << "frame " << frame << " at rest";
      }
      // The wall fills the central region: the rule on the wall's distance.
      EXPECT_EQ(truth.obstacle, rule_says_obstacle(wall.rule, *truth.distance_m, *truth.ttc_s))
          << "frame " << frame;
      obstacle_frames += truth.obstacle ? 1 : 0;
    }
    EXPECT_GT(obstacle_frames, 0);
    EXPECT_FALSE(truth_at(wall, 0).obstacle);
    EXPECT_TRUE(truth_at(wall, wall.frames - 1).obstacle);
  }
}

TEST(SceneRender, ClearScenariosHaveNoObstacleFrameForAnySuiteSeed) {
  int clear = 0;
  for (const Scenario& s : standard_suite(default_seeds())) {
    if (s.intent != Intent::clear) continue;
    ++clear;
    for (int frame = 0; frame < s.frames; frame += 10)
      EXPECT_FALSE(truth_at(s, frame).obstacle) << clip_name(s) << " frame " << frame;
    EXPECT_FALSE(truth_at(s, s.frames - 1).obstacle) << clip_name(s);
  }
  EXPECT_GE(clear, 4 * 6);
  const auto suite = standard_scenarios(3);
  // Floor only: nothing that is not floor in the central region at all.
  const Scenario floor = find(suite, "plain_floor_from_above");
  const RenderedFrame floor_frame = render_frame(floor, 40);
  EXPECT_FALSE(floor_frame.truth.distance_m.has_value());
  EXPECT_DOUBLE_EQ(floor_frame.truth.pitch_deg, floor.pitch_deg);
  EXPECT_LT(floor.pitch_deg, -40.0);
  // A sideways slide never closes in: TTC is infinite.
  const Scenario pan = find(suite, "sideways_pan");
  EXPECT_TRUE(std::isinf(*render_frame(pan, 30).truth.ttc_s));
}

TEST(SceneRender, ObstacleClipsEndAsObstacles) {
  for (const Scenario& s : standard_suite({1, 4})) {
    if (s.intent != Intent::obstacle_at_end) continue;
    EXPECT_FALSE(truth_at(s, 0).obstacle) << clip_name(s);
    const FrameTruth last = truth_at(s, s.frames - 1);
    EXPECT_TRUE(last.obstacle) << clip_name(s);
    ASSERT_TRUE(last.distance_m.has_value()) << clip_name(s);
    EXPECT_LT(*last.distance_m, s.rule.danger_distance_m) << clip_name(s) << " rests near";
  }
}

TEST(SceneRender, ApproachThenStopIsNearButNeverAnObstacle) {
  for (const uint32_t seed : {1U, 2U, 3U, 4U, 5U}) {
    const Scenario s = find(standard_scenarios(seed), "obstacle_approach_stop");
    const FrameTruth first = truth_at(s, 0);
    for (int frame = 0; frame < s.frames; frame += 3) {
      const FrameTruth truth = truth_at(s, frame);
      EXPECT_FALSE(truth.obstacle) << clip_name(s) << " frame " << frame;
      ASSERT_TRUE(truth.distance_m.has_value()) << clip_name(s) << " frame " << frame;
      EXPECT_GT(*truth.distance_m, s.rule.danger_distance_m) << clip_name(s) << " frame " << frame;
      EXPECT_GE(*truth.ttc_s, *s.rule.danger_ttc_s) << clip_name(s) << " frame " << frame;
    }
    // It does come near, and ends at rest.
    const FrameTruth last = truth_at(s, s.frames - 1);
    EXPECT_LT(*last.distance_m, 2.6) << clip_name(s);
    EXPECT_LT(*last.distance_m, *first.distance_m - 1.0) << clip_name(s);
    EXPECT_TRUE(std::isinf(*last.ttc_s)) << clip_name(s);
  }
}

TEST(SceneRender, LevelFloorObjectIsAnObstacleExactlyByTheRule) {
  for (const uint32_t seed : {1U, 2U, 3U, 4U}) {
    const Scenario s = find(standard_scenarios(seed), "floor_object_level");
    EXPECT_EQ(s.pitch_deg, 0.0);
    // The object's front face: the nearest non-floor quad along +z.
    double front = std::numeric_limits<double>::infinity();
    for (const Quad& quad : s.scene.quads)
      if (!quad.floor) front = std::min(front, quad.origin[2]);
    int obstacle_frames = 0;
    int near_frames = 0;
    for (int frame = 0; frame < s.frames; ++frame) {
      const double t = frame / s.fps;
      const Pose pose = pose_at(s.path, t);
      EXPECT_EQ(pose.pitch_deg, 0.0);
      const FrameTruth truth = truth_at(s, frame);
      ASSERT_TRUE(truth.distance_m.has_value()) << clip_name(s) << " frame " << frame;
      // The labels follow the stated rule on their own columns...
      EXPECT_EQ(truth.obstacle, rule_says_obstacle(s.rule, *truth.distance_m, *truth.ttc_s))
          << clip_name(s) << " frame " << frame;
      // ...and the geometry: once the object covers the path region its
      // distance is the camera's to the front face.
      const double geometric = front - pose.position[2];
      const double speed = closing_speed(s, t);
      const double geometric_ttc =
          speed > 1e-6 ? geometric / speed : std::numeric_limits<double>::infinity();
      if (geometric < 1.2) {
        EXPECT_NEAR(*truth.distance_m, geometric, 1e-3) << clip_name(s) << " frame " << frame;
        EXPECT_EQ(truth.obstacle, rule_says_obstacle(s.rule, geometric, geometric_ttc))
            << clip_name(s) << " frame " << frame;
      }
      if (geometric < s.rule.danger_distance_m) {
        EXPECT_TRUE(truth.obstacle) << clip_name(s) << " frame " << frame;
        ++near_frames;
      }
      if (!rule_says_obstacle(s.rule, geometric, geometric_ttc)) {
        EXPECT_FALSE(truth.obstacle) << clip_name(s) << " frame " << frame;
      }
      obstacle_frames += truth.obstacle ? 1 : 0;
    }
    EXPECT_GT(near_frames, 5) << clip_name(s);
    if (s.speed_mps * *s.rule.danger_ttc_s > 1.2 * s.rule.danger_distance_m) {
      EXPECT_GT(obstacle_frames, near_frames) << clip_name(s) << ": the TTC rule fires first";
    }
  }
}

TEST(SceneRender, FloorObjectBecomesAnObstacleAsTheCameraPassesOverIt) {
  const Scenario s = find(standard_scenarios(1), "floor_object_from_above");
  EXPECT_FALSE(render_frame(s, 0).truth.obstacle);  // box not yet in the central region
  bool seen = false;
  for (int frame = 0; frame < s.frames; frame += 3) seen |= truth_at(s, frame).obstacle;
  EXPECT_TRUE(seen);
}

TEST(SceneRender, WithoutATtcRuleOnlyTheDistanceCounts) {
  Scenario s = find(standard_scenarios(1), "plain_wall_approach");
  s.rule.danger_ttc_s.reset();
  bool ttc_below_two = false;
  for (int frame = 0; frame < s.frames; frame += 3) {
    const FrameTruth truth = truth_at(s, frame);
    EXPECT_EQ(truth.obstacle, *truth.distance_m < s.rule.danger_distance_m) << frame;
    ttc_below_two |= *truth.distance_m > 1.0 && *truth.ttc_s < 2.0;
  }
  EXPECT_TRUE(ttc_below_two);  // frames the default rule would have called obstacles
  EXPECT_EQ(camera_yaml(s).find("ttc_s"), std::string::npos);
}

TEST(SceneRender, SeedsDrawDifferentCamerasWithinTheRanges) {
  std::map<std::string, std::set<double>> heights;
  std::map<std::string, std::set<double>> speeds;
  double lowest = 10.0;
  double highest = 0.0;
  double slowest = 10.0;
  double fastest = 0.0;
  for (const uint32_t seed : default_seeds()) {
    for (const Scenario& s : standard_scenarios(seed)) {
      EXPECT_EQ(s.seed, seed);
      EXPECT_EQ(clip_name(s), s.name + "-s" + std::to_string(seed));
      EXPECT_GE(s.camera_height_m, kMinCameraHeightM) << clip_name(s);
      EXPECT_LE(s.camera_height_m, kMaxCameraHeightM) << clip_name(s);
      EXPECT_GE(s.speed_mps, kMinSpeedMps) << clip_name(s);
      EXPECT_LE(s.speed_mps, kMaxSpeedMps) << clip_name(s);
      EXPECT_GE(s.frames, 60) << clip_name(s);
      EXPECT_LE(s.frames, 120) << clip_name(s);
      // What is stated is what is rendered: the height (to the centimetre) and
      // the speed of the path's first moving segment.
      EXPECT_DOUBLE_EQ(s.path.front().pose.position[1], s.camera_height_m) << clip_name(s);
      EXPECT_NEAR(std::round(s.camera_height_m * 100.0), s.camera_height_m * 100.0, 1e-9);
      EXPECT_NEAR(cv::norm(pose_at(s.path, 0.2).position - pose_at(s.path, 0.1).position) / 0.1,
                  s.speed_mps, 1e-6)
          << clip_name(s);
      heights[s.name].insert(s.camera_height_m);
      speeds[s.name].insert(s.speed_mps);
      lowest = std::min(lowest, s.camera_height_m);
      highest = std::max(highest, s.camera_height_m);
      slowest = std::min(slowest, s.speed_mps);
      fastest = std::max(fastest, s.speed_mps);
    }
  }
  EXPECT_EQ(heights.size(), 15U);
  for (const auto& [name, values] : heights) EXPECT_GE(values.size(), 3U) << name;
  for (const auto& [name, values] : speeds) EXPECT_GE(values.size(), 3U) << name;
  // The suite spans the ranges, not one corner of them.
  EXPECT_LT(lowest, 0.45);
  EXPECT_GT(highest, 1.3);
  EXPECT_LT(slowest, 0.4);
  EXPECT_GT(fastest, 1.5);
  // Another seed, another scene (not only other textures).
  const Scenario a = find(standard_scenarios(1), "colourful_obstacle_approach");
  const Scenario b = find(standard_scenarios(2), "colourful_obstacle_approach");
  EXPECT_NE(*truth_at(a, 0).distance_m, *truth_at(b, 0).distance_m);
}

TEST(SceneRender, LightingDriftsAndStepsAndBlurGrowsWithSpeed) {
  Nuisances n;
  n.exposure_amplitude = 0.0;
  n.drift_per_s = 0.02;
  n.light_step_s = 2.0;
  n.light_step_gain = 1.4;
  EXPECT_NEAR(exposure_gain(n, 1.0), 1.02, 1e-12);
  EXPECT_NEAR(exposure_gain(n, 2.0 + 1e-6) / exposure_gain(n, 2.0 - 1e-6), 1.4, 1e-6);
  n.noise_sigma = 0.0;
  n.blur_sigma = 0.0;
  const cv::Mat flat(40, 40, CV_8UC3, cv::Scalar::all(100));
  EXPECT_NEAR(cv::mean(apply_nuisances(flat, n, 3.0, 1, 0))[0], 100 * 1.06 * 1.4, 1.0);
  // The suite has steps and blur on both sides of the split.
  for (const auto& seeds :
       {split_seeds(default_seeds()).tune, split_seeds(default_seeds()).report}) {
    int steps = 0;
    int blurred = 0;
    for (const Scenario& s : standard_suite(seeds)) {
      steps += s.nuisances.light_step_s ? 1 : 0;
      blurred += s.nuisances.shutter_s > 0.0 ? 1 : 0;
      EXPECT_NE(s.nuisances.drift_per_s, 0.0);
    }
    EXPECT_GT(steps, 3);
    EXPECT_GT(blurred, 3);
  }
  // Motion blur follows the speed: the same view, the shutter open while the
  // camera moves slowly or fast, is sharper for the slow one.
  const Scenario s = find(standard_scenarios(1), "colourful_obstacle_approach");
  const Pose pose = pose_at(s.path, 2.0);
  const RenderedView view = render(s.scene, s.camera, pose);
  const auto shutter = [&](double speed) {
    std::vector<Pose> poses;
    for (int k = 0; k < 5; ++k) {
      Pose p = pose;
      p.position[2] += speed * 0.05 * (k / 4.0 - 0.5);
      poses.push_back(p);
    }
    return poses;
  };
  const auto sharpness = [](const cv::Mat& image) {
    cv::Mat gray;
    cv::Mat edges;
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
    cv::Laplacian(gray, edges, CV_32F);
    return cv::mean(cv::abs(edges))[0];
  };
  const double still = sharpness(motion_blur(view, s.camera, shutter(0.0)));
  const double slow = sharpness(motion_blur(view, s.camera, shutter(0.5)));
  const double fast = sharpness(motion_blur(view, s.camera, shutter(2.0)));
  EXPECT_NEAR(still, sharpness(view.image), 0.05 * still);
  EXPECT_LT(slow, 0.97 * still);
  EXPECT_LT(fast, 0.8 * slow);
}

TEST(SceneRender, CameraSidecarAndLabelsAreWrittenAsDocumented) {
  const TempDir dir;
  Scenario s = find(standard_scenarios(2), "floor_object_level");
  s.camera.width = 160;  // the same geometry and labels' rule, a quarter of the pixels
  s.camera.height = 120;
  write_scenario(s, dir.path());
  const fs::path clip = dir / clip_name(s);
  for (const char* file : {"video.avi", "labels.csv", "imu.csv", "camera.yaml"})
    EXPECT_TRUE(fs::exists(clip / file)) << file;
  const YAML::Node root = YAML::LoadFile((clip / "camera.yaml").string());
  ASSERT_TRUE(root.IsMap());
  EXPECT_EQ(root.size(), 2U);
  const YAML::Node camera = root["camera"];
  const YAML::Node danger = root["danger"];
  ASSERT_TRUE(camera.IsMap());
  ASSERT_TRUE(danger.IsMap());
  std::set<std::string> camera_keys;
  for (const auto& entry : camera) camera_keys.insert(entry.first.as<std::string>());
  EXPECT_EQ(camera_keys, (std::set<std::string>{"height_m", "hfov_deg", "pitch_deg", "roll_deg"}));
  std::set<std::string> danger_keys;
  for (const auto& entry : danger) danger_keys.insert(entry.first.as<std::string>());
  EXPECT_EQ(danger_keys, (std::set<std::string>{"distance_m", "ttc_s"}));
  EXPECT_DOUBLE_EQ(camera["height_m"].as<double>(), s.camera_height_m);
  EXPECT_DOUBLE_EQ(camera["hfov_deg"].as<double>(), 60.0);
  EXPECT_DOUBLE_EQ(camera["pitch_deg"].as<double>(), 0.0);
  EXPECT_DOUBLE_EQ(camera["roll_deg"].as<double>(), 0.0);
  const auto distance_rule = danger["distance_m"].as<double>();
  const auto ttc_rule = danger["ttc_s"].as<double>();
  EXPECT_DOUBLE_EQ(distance_rule, 1.0);
  EXPECT_DOUBLE_EQ(ttc_rule, 2.0);
  EXPECT_EQ(
      read_text(clip / "camera.yaml").rfind("# camera of this clip, as rendered\ncamera:\n", 0),
      0U);
  // Every row of labels.csv follows the rule the sidecar states.
  std::ifstream labels(clip / "labels.csv");
  std::string line;
  std::getline(labels, line);
  EXPECT_EQ(line, "frame,obstacle,distance_m,ttc_s");
  int rows = 0;
  int obstacles = 0;
  while (std::getline(labels, line)) {
    std::stringstream row(line);
    std::string frame;
    std::string obstacle;
    std::string distance;
    std::string ttc;
    std::getline(row, frame, ',');
    std::getline(row, obstacle, ',');
    std::getline(row, distance, ',');
    std::getline(row, ttc, ',');
    ASSERT_FALSE(distance.empty()) << line;
    const double ttc_value =
        ttc == "inf" ? std::numeric_limits<double>::infinity() : std::stod(ttc);
    const bool expected = std::stod(distance) < distance_rule || ttc_value < ttc_rule;
    EXPECT_EQ(obstacle, expected ? "1" : "0") << line;
    ++rows;
    obstacles += obstacle == "1" ? 1 : 0;
  }
  EXPECT_EQ(rows, s.frames);
  EXPECT_GT(obstacles, 0);
  // A pitched camera states its pitch.
  const Scenario above = find(standard_scenarios(2), "floor_object_from_above");
  const YAML::Node above_camera = YAML::Load(camera_yaml(above))["camera"];
  EXPECT_NEAR(above_camera["pitch_deg"].as<double>(), above.pitch_deg, 1e-9);
  EXPECT_LT(above.pitch_deg, -45.0);
}

std::vector<std::string> clip_names(const YAML::Node& manifest) {
  std::vector<std::string> names;
  for (const YAML::Node& clip : manifest["clips"]) names.push_back(clip["name"].as<std::string>());
  return names;
}

std::vector<std::string> names_of(const std::vector<Scenario>& clips) {
  std::vector<std::string> names;
  names.reserve(clips.size());
  for (const Scenario& s : clips) names.push_back(clip_name(s));
  return names;
}

TEST(SceneRender, SplitPutsEachSeedOnOneSideWithEveryScenarioOnBoth) {
  const SeedSplit split = split_seeds(default_seeds());
  EXPECT_EQ(split.tune, (std::vector<uint32_t>{1, 2}));
  EXPECT_EQ(split.report, (std::vector<uint32_t>{3, 4}));
  const SeedSplit odd = split_seeds({9, 4, 7});
  EXPECT_EQ(odd.tune, (std::vector<uint32_t>{9, 4}));
  EXPECT_EQ(odd.report, (std::vector<uint32_t>{7}));

  const std::vector<Scenario> suite = standard_suite(default_seeds());
  const TempDir dir;
  EXPECT_EQ(write_manifests(suite, default_seeds(), dir.path()).size(), 3U);
  const YAML::Node all = YAML::LoadFile((dir / "manifest.yaml").string());
  const YAML::Node tune = YAML::LoadFile((dir / "tune.yaml").string());
  const YAML::Node report = YAML::LoadFile((dir / "report.yaml").string());
  EXPECT_EQ(clip_names(all), names_of(suite));
  std::map<std::string, std::set<uint32_t>> side_of_seed;
  std::map<std::string, std::set<std::string>> scenarios_of_side;
  for (const auto& [side, manifest] : {std::pair{"tune", tune}, std::pair{"report", report}}) {
    for (const YAML::Node& clip : manifest["clips"]) {
      const auto name = clip["name"].as<std::string>();
      const Scenario& s = *std::find_if(suite.begin(), suite.end(),
                                        [&](const Scenario& x) { return clip_name(x) == name; });
      side_of_seed[side].insert(s.seed);
      scenarios_of_side[side].insert(s.name);
      EXPECT_EQ(clip["camera"].as<std::string>(), name + "/camera.yaml");
      EXPECT_EQ(clip["source"].as<std::string>(), name + "/video.avi");
    }
  }
  EXPECT_EQ(side_of_seed["tune"], (std::set<uint32_t>{1, 2}));
  EXPECT_EQ(side_of_seed["report"], (std::set<uint32_t>{3, 4}));
  EXPECT_EQ(scenarios_of_side["tune"].size(), 15U);
  EXPECT_EQ(scenarios_of_side["tune"], scenarios_of_side["report"]);
  EXPECT_EQ(tune["clips"].size() + report["clips"].size(), all["clips"].size());

  // One seed: no split, and no stale side files left behind.
  EXPECT_EQ(write_manifests(standard_suite({5}), {5}, dir.path()).size(), 1U);
  EXPECT_FALSE(fs::exists(dir / "tune.yaml"));
  EXPECT_FALSE(fs::exists(dir / "report.yaml"));
}

TEST(SceneRender, RepositoryManifestsListTheDefaultSuiteAndItsSplit) {
  const fs::path eval = fs::path(MONOCLE_SOURCE_DIR) / "eval";
  const std::vector<Scenario> suite = standard_suite(default_seeds());
  const SeedSplit split = split_seeds(default_seeds());
  for (const auto& [file, seeds] :
       {std::pair{"generated.yaml", default_seeds()}, std::pair{"generated-tune.yaml", split.tune},
        std::pair{"generated-report.yaml", split.report}}) {
    const YAML::Node manifest = YAML::LoadFile((eval / file).string());
    EXPECT_EQ(clip_names(manifest), names_of(clips_of_seeds(suite, seeds))) << file;
    for (const YAML::Node& clip : manifest["clips"]) {
      const std::string dir = "../build/scenarios/" + clip["name"].as<std::string>();
      EXPECT_EQ(clip["source"].as<std::string>(), dir + "/video.avi") << file;
      EXPECT_EQ(clip["labels"].as<std::string>(), dir + "/labels.csv") << file;
      EXPECT_EQ(clip["imu"].as<std::string>(), dir + "/imu.csv") << file;
      EXPECT_EQ(clip["camera"].as<std::string>(), dir + "/camera.yaml") << file;
    }
  }
}

TEST(SceneRender, DeterministicForASeed) {
  const Scenario a = find(standard_scenarios(7), "mixed_tour");
  const Scenario b = find(standard_scenarios(7), "mixed_tour");
  const Scenario c = find(standard_scenarios(8), "mixed_tour");
  const RenderedFrame first = render_frame(a, 20);
  const RenderedFrame again = render_frame(b, 20);
  const RenderedFrame other = render_frame(c, 20);
  EXPECT_EQ(cv::norm(first.image, again.image, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(first.image, other.image, cv::NORM_L1), 0.0);
  EXPECT_EQ(format_label_row(20, first.truth), format_label_row(20, again.truth));
  EXPECT_EQ(camera_yaml(a), camera_yaml(b));
}

TEST(SceneRender, ColourfulBoxIsFarMoreVariedThanThePlainWall) {
  const auto suite = standard_scenarios(1);
  const auto spread = [](const Scenario& s) {
    cv::Mat gray;
    cv::cvtColor(render_frame(s, s.frames - 1).image, gray, cv::COLOR_BGR2GRAY);
    const cv::Rect central(gray.cols / 4, gray.rows / 4, gray.cols / 2, gray.rows / 2);
    cv::Scalar mean;
    cv::Scalar deviation;
    cv::meanStdDev(gray(central), mean, deviation);
    return deviation[0];
  };
  EXPECT_LT(spread(find(suite, "plain_wall_approach")), 6.0);  // noise only
  EXPECT_GT(spread(find(suite, "colourful_obstacle_approach")), 25.0);
  EXPECT_LT(spread(find(suite, "low_contrast_approach")), 12.0);
}

}  // namespace
