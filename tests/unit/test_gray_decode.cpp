// Decoding straight to gray when nothing of the run needs colour
// (SourceOptions::colour): a folder's JPEG images come out of libjpeg as its
// luma plane, which is then the frame's gray plane and image alike; every
// other decoder keeps decoding as in colour. The run asks for colour when an
// agent reads it or an output draws the frames (--overlay, --serve); the
// source's description in the summary says when it decoded to gray.
#include "host_process.hpp"

#include "monocle/hardware/frame_source.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using monocle::CapturedFrame;
using monocle::FrameSource;
using monocle::SourceOptions;
using monocle::test::HostRun;
using monocle::test::TempDir;
using nlohmann::json;

constexpr int kFrames = 4;

// A colourful frame (hue bars over a gradient): its gray differs from every
// single channel, and JPEG's chroma is far from flat.
cv::Mat colour_frame(int index) {
  cv::Mat frame(120, 160, CV_8UC3);
  for (int y = 0; y < frame.rows; ++y) {
    for (int x = 0; x < frame.cols; ++x) {
      frame.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>((x * 3 + index * 10) % 256),
                                            static_cast<uchar>(y * 2), static_cast<uchar>(255 - x));
    }
  }
  cv::rectangle(frame, {20, 20, 40, 30}, cv::Scalar(255, 0, 0), cv::FILLED);
  return frame;
}

// `dir`/frames holding kFrames colour images of the extension given.
fs::path write_folder(const TempDir& dir, const std::string& extension) {
  fs::path folder = dir / "frames";
  fs::create_directories(folder);
  for (int i = 0; i < kFrames; ++i) {
    const fs::path file = folder / ("frame" + std::to_string(i) + extension);
    if (!cv::imwrite(file.string(), colour_frame(i))) {
      throw std::runtime_error("cannot write " + file.string());
    }
  }
  return folder;
}

std::unique_ptr<FrameSource> open(const std::string& source, bool colour) {
  SourceOptions options;
  options.source = source;
  options.fps = 10.0;
  options.colour = colour;
  return monocle::open_frame_source(options);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(GrayDecode, AJpegFolderWithoutColourDecodesToGray) {
  const TempDir dir;
  const fs::path folder = write_folder(dir, ".jpg");
  const std::unique_ptr<FrameSource> source = open(folder.string(), false);
  EXPECT_TRUE(contains(source->describe(), "decoded to gray")) << source->describe();
  CapturedFrame frame;
  int frames = 0;
  while (source->next(frame)) {
    ++frames;
    ASSERT_EQ(frame.image.type(), CV_8UC1) << "frame " << frames;
    EXPECT_EQ(frame.gray.data, frame.image.data) << "the gray plane is the decoded frame";
    EXPECT_EQ(frame.gray.size(), cv::Size(160, 120));
    // libjpeg's luma against the gray of its colour output: the same
    // picture, within JPEG's rounding.
    const cv::Mat colour = cv::imread((folder / ("frame" + std::to_string(frames - 1) + ".jpg")));
    cv::Mat expected;
    cv::cvtColor(colour, expected, cv::COLOR_BGR2GRAY);
    EXPECT_LE(cv::norm(frame.gray, expected, cv::NORM_INF), 16.0);
    EXPECT_LE(cv::norm(frame.gray, expected, cv::NORM_L1) / static_cast<double>(expected.total()),
              1.0);
  }
  EXPECT_EQ(frames, kFrames);
}

// Opens a folder of `extension` images with `colour` and expects it to decode
// as in colour (BGR, not described as gray); returns the first frame's gray.
cv::Mat expect_decoded_in_colour(const std::string& extension, bool colour) {
  const TempDir dir;
  const std::unique_ptr<FrameSource> source = open(write_folder(dir, extension).string(), colour);
  EXPECT_FALSE(contains(source->describe(), "gray")) << source->describe();
  CapturedFrame frame;
  if (!source->next(frame)) return {};
  EXPECT_EQ(frame.image.type(), CV_8UC3);
  return frame.gray.clone();
}

TEST(GrayDecode, AJpegFolderInColourStaysColour) {
  EXPECT_EQ(expect_decoded_in_colour(".jpg", true).type(), CV_8UC1);
}

// OpenCV's PNG decoder makes gray by converting its colour output itself, no
// faster than colour and the host's conversion: PNGs decode as in colour.
TEST(GrayDecode, APngFolderDecodesAsInColour) {
  const cv::Mat gray = expect_decoded_in_colour(".png", false);
  cv::Mat expected;
  cv::cvtColor(colour_frame(0), expected, cv::COLOR_BGR2GRAY);
  ASSERT_EQ(gray.size(), expected.size());
  EXPECT_EQ(cv::norm(gray, expected, cv::NORM_INF), 0.0);
}

// A pipeline is the user's: one whose appsink gets GRAY8 delivers gray
// frames, the gray plane being the frame itself.
TEST(GrayDecode, AGray8PipelineIsTakenAsGray) {
  const std::unique_ptr<FrameSource> source = open(
      "videotestsrc num-buffers=3 ! video/x-raw,width=64,height=48 ! videoconvert ! "
      "video/x-raw,format=GRAY8 ! appsink",
      false);
  CapturedFrame frame;
  int frames = 0;
  while (source->next(frame)) {
    ++frames;
    ASSERT_EQ(frame.image.type(), CV_8UC1);
    EXPECT_EQ(frame.gray.data, frame.image.data);
    EXPECT_EQ(frame.gray.size(), cv::Size(64, 48));
  }
  EXPECT_EQ(frames, 3);
  EXPECT_FALSE(source->failure().has_value());
}

// The real binary on a JPEG folder with the agents `agents_yaml` and the
// options `extra`: the summary and the decision lines.
struct FolderRun {  // NOLINT(bugprone-exception-escape): nlohmann::json's implicit members
  json summary;
  std::vector<json> lines;
};

FolderRun run_folder(const TempDir& dir, const std::string& agents_yaml,
                     const std::vector<std::string>& extra = {}) {
  const fs::path plugins = monocle::test::plugin_folder_of(
      dir.path(),
      {"frames/monocle_agent_frame_probe_gray.so", "frozen_v1/monocle_agent_frozen_v1.so"});
  monocle::test::write_text(dir / "ontology.yaml", "version: 1\nagents:\n" + agents_yaml);
  std::vector<std::string> args{"run",
                                "--config",
                                (dir / "ontology.yaml").string(),
                                "--plugin-path",
                                plugins.string(),
                                "--source",
                                write_folder(dir, ".jpg").string(),
                                "--fps",
                                "10",
                                "--schedule",
                                "all-threads",
                                "--out",
                                (dir / "decisions.jsonl").string(),
                                "--summary",
                                (dir / "summary.json").string(),
                                "--log-level",
                                "warn"};
  args.insert(args.end(), extra.begin(), extra.end());
  const HostRun run = monocle::test::run_host(args);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  FolderRun result;
  std::ifstream summary(dir / "summary.json");
  result.summary = json::parse(summary, nullptr, false);
  result.lines = monocle::test::read_json_lines(dir / "decisions.jsonl");
  return result;
}

std::string source_of(const FolderRun& run) {
  return run.summary.is_object() ? run.summary.value("source", std::string()) : std::string();
}

TEST(GrayDecode, ARunWithoutColourReadersDecodesToGray) {
  const TempDir dir;
  const FolderRun run = run_folder(dir, "  frame_probe_gray: {}\n");
  EXPECT_TRUE(contains(source_of(run), "decoded to gray")) << source_of(run);
  ASSERT_EQ(run.lines.size(), static_cast<size_t>(kFrames));
  for (const json& line : run.lines) {
    const json& values = line["agents"]["frame_probe_gray"]["values"];
    EXPECT_EQ(values["image_colour"], 0.0) << line.dump();
    EXPECT_EQ(values["image_width"], 160.0);
  }
}

// frozen_v1 is of revision 1: it cannot say, so it counts as reading colour.
TEST(GrayDecode, AColourReaderKeepsTheFramesInColour) {
  const TempDir dir;
  const FolderRun run = run_folder(dir, "  frame_probe_gray: {}\n  frozen_v1: {}\n");
  EXPECT_FALSE(contains(source_of(run), "gray")) << source_of(run);
  ASSERT_EQ(run.lines.size(), static_cast<size_t>(kFrames));
  for (const json& line : run.lines) {
    EXPECT_EQ(line["agents"]["frame_probe_gray"]["values"]["image_colour"], 1.0) << line.dump();
  }
}

TEST(GrayDecode, AnOverlayKeepsTheFramesInColour) {
  const TempDir dir;
  const FolderRun run =
      run_folder(dir, "  frame_probe_gray: {}\n", {"--overlay", (dir / "overlay.avi").string()});
  EXPECT_FALSE(contains(source_of(run), "gray")) << source_of(run);
  EXPECT_TRUE(fs::exists(dir / "overlay.avi"));
}

TEST(GrayDecode, TheLiveViewKeepsTheFramesInColour) {
  const TempDir dir;
  const FolderRun run = run_folder(dir, "  frame_probe_gray: {}\n", {"--serve", "127.0.0.1:0"});
  EXPECT_FALSE(contains(source_of(run), "gray")) << source_of(run);
}

// --only an agent that reads no colour, among others that do: gray.
TEST(GrayDecode, OnlyTheAgentsOfTheRunCount) {
  const TempDir dir;
  const FolderRun run =
      run_folder(dir, "  frame_probe_gray: {}\n  frozen_v1: {}\n", {"--only", "frame_probe_gray"});
  EXPECT_TRUE(contains(source_of(run), "decoded to gray")) << source_of(run);
}

}  // namespace
