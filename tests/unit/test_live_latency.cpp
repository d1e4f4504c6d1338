// Bounded latency when the source is faster than the agents: the real
// monocle binary and the real plugins on a live GStreamer pipeline and on a
// --realtime file, both at a frame rate the agents cannot keep up with. The
// source drops what the run cannot take (latest frame wins), the summary
// counts it, and capture-to-decision latency stays bounded instead of
// growing with a queue: its p99 within the run's own bound, one frame period
// plus the slowest agent's estimation (summary latency_bound_ms,
// output/latency_bound.hpp).
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <iostream>
#include <string>
#include <vector>

namespace {

using monocle::test::read_json_lines;
using monocle::test::run_host;
using monocle::test::TempDir;

// Generous: far above the few frame periods a run that drops needs, far
// below the seconds a queue of a few hundred frames would take.
constexpr double kLatencyBoundMs = 500.0;
// Decisions a run needs for its latency to be judged against its own bound:
// fewer, and the agents that estimate one frame in ten have estimated once
// or twice, or not at all.
constexpr uint64_t kJudgedDecisions = 20;

monocle::test::HostRun run(const TempDir& dir, std::vector<std::string> source_args) {
  std::vector<std::string> args{"run",
                                "--config",
                                std::string(MONOCLE_SOURCE_DIR) + "/config/ontology.yaml",
                                "--plugin-path",
                                MONOCLE_PLUGIN_DIR,
                                "--pitch",
                                "-10",
                                "--out",
                                (dir / "decisions.jsonl").string(),
                                "--summary",
                                (dir / "summary.json").string()};
  args.insert(args.end(), source_args.begin(), source_args.end());
  return run_host(args);
}

nlohmann::json summary_of(const TempDir& dir) {
  return nlohmann::json::parse(monocle::test::read_text(dir / "summary.json"));
}

// What every run that falls behind its source shows: frames dropped and
// counted (decided + dropped = produced, the decided ones numbered in
// order), and latency bounded and not growing from the first decisions to
// the last.
void expect_dropped_and_bounded(const TempDir& dir, uint64_t produced) {
  const nlohmann::json summary = summary_of(dir);
  SCOPED_TRACE(summary.dump(2));
  const auto frames = summary.at("frames").get<uint64_t>();
  const auto dropped = summary.at("frames_dropped").get<uint64_t>();
  EXPECT_GT(dropped, 0U) << "the source is faster than the agents";
  EXPECT_EQ(frames + dropped, produced) << "every frame is decided or counted as dropped";

  const std::vector<nlohmann::json> lines = read_json_lines(dir / "decisions.jsonl");
  ASSERT_EQ(lines.size(), frames);
  for (size_t i = 1; i < lines.size(); ++i) {
    EXPECT_GT(lines[i].at("frame").get<uint64_t>(), lines[i - 1].at("frame").get<uint64_t>());
  }

  const nlohmann::json& latency = summary.at("latency_ms");
  ASSERT_TRUE(latency.is_object());
  EXPECT_EQ(latency.at("decisions").get<uint64_t>(), frames);
  EXPECT_LE(latency.at("p50").get<double>(), latency.at("p95").get<double>());
  EXPECT_LE(latency.at("p95").get<double>(), latency.at("p99").get<double>());
  EXPECT_LT(latency.at("p99").get<double>(), kLatencyBoundMs);
  // Issue 14's target, judged on the run's own figures: the frame period
  // from the source's rate, the slowest estimation from the agents' calls.
  // Judged on the decisions after the first (steady_p99): the first waits
  // for every agent's first call at once (measured 133 ms at load 6.6 with
  // two of these tests side by side, against 10-12 ms for the others), and
  // a run that decides fewer than 100 frames has it as its p99. A run
  // starved of CPU can decide almost nothing (one frame of the --realtime
  // file, at load 7.5 with two of these tests side by side: its grabs fell
  // behind the 3.3 ms period, so every frame but one was passed over); with
  // the agents' estimations not even run, it has no bound to judge.
  if (latency.at("decisions").get<uint64_t>() < kJudgedDecisions) {
    std::cout << "latency bound not judged: " << latency.at("decisions")
              << " decision(s), fewer than " << kJudgedDecisions << "\n";
    return;
  }
  ASSERT_TRUE(summary.at("latency_bound_ms").is_number()) << "the source has a rate";
  const double period = summary.at("frame_period_ms").get<double>();
  const double slowest = summary.at("slowest_estimation").at("p99_ms").get<double>();
  EXPECT_DOUBLE_EQ(summary.at("latency_bound_ms").get<double>(), period + slowest);
  EXPECT_LE(latency.at("steady_p99").get<double>(), summary.at("latency_bound_ms").get<double>())
      << "p99 latency after the first decision above one frame period (" << period
      << " ms) + the slowest agent's "
      << "estimation (" << summary.at("slowest_estimation").at("agent") << ", " << slowest
      << " ms)";
  // A queue would make the last decisions' latency grow with the run; with
  // frames dropped it stays of the order of the first ones.
  const double early = latency.at("early_p50").get<double>();
  const double late = latency.at("late_p50").get<double>();
  EXPECT_LT(late, std::max(3.0 * early, early + 100.0)) << "early " << early << ", late " << late;
}

TEST(LiveLatency, LivePipelineFasterThanTheAgentsDropsFramesAndStaysBounded) {
  const TempDir dir;
  // 300 fps of 1280x720 for 3 s: several times what the agents can decide.
  constexpr uint64_t kBuffers = 900;
  const std::string pipeline =
      "videotestsrc is-live=true pattern=ball num-buffers=" + std::to_string(kBuffers) +
      " ! video/x-raw,width=1280,height=720,framerate=300/1 ! "
      "videoconvert ! appsink";
  const auto result = run(dir, {"--source", pipeline});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("dropped"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("latency capture to decision"), std::string::npos) << result.err;
  expect_dropped_and_bounded(dir, kBuffers);
}

// A moving bright square on a gradient, 1280x720 at 300 fps: decoding and
// the agents together take longer than the 3.3 ms a frame has.
std::filesystem::path write_fast_clip(const TempDir& dir, int frames) {
  std::filesystem::path file = dir / "fast.avi";
  cv::VideoWriter writer(file.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                         300.0, cv::Size(1280, 720));
  EXPECT_TRUE(writer.isOpened());
  cv::Mat gradient(720, 1280, CV_8UC3);
  for (int y = 0; y < gradient.rows; ++y) {
    const int level = 40 + y * 150 / gradient.rows;
    gradient.row(y).setTo(cv::Scalar::all(level));
  }
  for (int i = 0; i < frames; ++i) {
    cv::Mat frame = gradient.clone();
    cv::rectangle(frame, cv::Rect(100 + 2 * i, 200, 120 + i / 2, 120 + i / 2),
                  cv::Scalar(230, 230, 230), cv::FILLED);
    writer.write(frame);
  }
  return file;
}

TEST(LiveLatency, RealtimeFileFasterThanTheAgentsDropsFramesAndStaysBounded) {
  const TempDir dir;
  constexpr int kFrames = 450;
  const std::filesystem::path clip = write_fast_clip(dir, kFrames);
  const auto result = run(dir, {"--source", clip.string(), "--realtime"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  expect_dropped_and_bounded(dir, kFrames);
}

TEST(LiveLatency, FileWithoutRealtimeDecidesEveryFrame) {
  const TempDir dir;
  constexpr int kFrames = 30;
  const std::filesystem::path clip = write_fast_clip(dir, kFrames);
  const auto result = run(dir, {"--source", clip.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json summary = summary_of(dir);
  EXPECT_EQ(summary.at("frames"), kFrames);
  EXPECT_EQ(summary.at("frames_dropped"), 0);
  EXPECT_EQ(summary.at("latency_ms").at("decisions"), kFrames);
}

}  // namespace
