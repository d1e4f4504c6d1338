// What the hang guard promises a call it abandons (schedule/hang_guard.hpp):
// what the call was handed stays as it was until the call comes back, while
// the run goes on with later frames. The faulty agent's slow_confidence takes
// 5.6 s in evaluate_confidence() on frame 10, past the in-process deadline
// (5 s), so the host abandons it and decodes frames 11.. meanwhile; when it
// comes back it checks that its frame is still frame 10 with the same pixels
// (before the session retired abandoned inputs, the next frames were decoded
// over them and its message list was freed under it), then the scheduler
// reads that frame's messages (which ASan would catch if they were freed).
// The clip is 600 generated frames, each different, so the run is still
// going (seconds of frames left) when the call comes back.
#include "host_process.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

using monocle::test::read_json_lines;
using monocle::test::read_text;
using monocle::test::run_host;
using monocle::test::TempDir;
using monocle::test::write_text;

constexpr int kFrames = 600;

// A folder of kFrames small PNGs, a gradient shifted one step per frame, so
// no two frames have the same pixels.
std::filesystem::path write_clip(const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  cv::Mat image(240, 320, CV_8UC1);
  for (int frame = 0; frame < kFrames; ++frame) {
    for (int row = 0; row < image.rows; ++row) {
      for (int column = 0; column < image.cols; ++column) {
        image.at<uint8_t>(row, column) = static_cast<uint8_t>((row + column + frame) % 256);
      }
    }
    cv::putText(image, std::to_string(frame), {20, 120}, cv::FONT_HERSHEY_SIMPLEX, 2.0, 255, 3);
    char name[16];
    std::snprintf(name, sizeof(name), "%04d.png", frame);
    EXPECT_TRUE(cv::imwrite((folder / name).string(), image));
  }
  return folder;
}

class HangGuardInputs : public ::testing::TestWithParam<std::string> {};

TEST_P(HangGuardInputs, AnAbandonedCallKeepsItsFrameWhileTheRunGoesOn) {
  const TempDir dir;
  write_text(dir / "ontology.yaml", "version: 1\nhost:\n  schedule: " + GetParam() +
                                        "\nagents:\n  optical_flow: {}\n"
                                        "  appearance_variation: {}\n  test_faulty:\n"
                                        "    weight: 0.1\n    period: {min: 1, max: 1}\n"
                                        "    params: {how: slow_confidence, on_frame: 10, "
                                        "slow_ms: 5600}\n");
  const std::filesystem::path report = dir / "report.txt";
  ASSERT_EQ(setenv("MONOCLE_TEST_FAULTY_REPORT", report.c_str(), 1), 0);
  const auto run = run_host({"run", "--config", (dir / "ontology.yaml").string(), "--source",
                             write_clip(dir / "frames").string(), "--plugin-path",
                             std::string(MONOCLE_TEST_PLUGIN_DIR) + "/faulty", "--out",
                             (dir / "out.jsonl").string(), "--summary",
                             (dir / "summary.json").string(), "--fps", "30"});
  unsetenv("MONOCLE_TEST_FAULTY_REPORT");
  ASSERT_EQ(run.exit_code, 0) << run.err;

  // The call was abandoned, and the run went on past it.
  const auto summary = nlohmann::json::parse(read_text(dir / "summary.json"));
  for (const auto& agent : summary.at("agents")) {
    if (agent.at("id") != "test_faulty") continue;
    EXPECT_NE(agent.at("quarantine_reason").get<std::string>().find("hang"), std::string::npos)
        << agent.dump();
  }
  const auto lines = read_json_lines(dir / "out.jsonl");
  ASSERT_EQ(lines.size(), static_cast<size_t>(kFrames));

  // It came back before the run ended and found its frame as it was handed.
  ASSERT_TRUE(std::filesystem::exists(report)) << "the slow call never came back\n" << run.err;
  EXPECT_EQ(read_text(report), "frame_kept 1\npixels_kept 1\n");
}

INSTANTIATE_TEST_SUITE_P(BothSchedules, HangGuardInputs,
                         ::testing::Values("adaptive", "all-threads"), [](const auto& test_param) {
                           return test_param.param == "adaptive" ? std::string("adaptive")
                                                                 : std::string("all_threads");
                         });

}  // namespace
