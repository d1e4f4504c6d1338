// Frame sources: video files the test writes itself, image folders, live
// sources stood in for by pipelines and file:// URLs, real clips when present.
#include "monocle/base/diagnostics.hpp"
#include "monocle/hardware/frame_source.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <thread>
#include <vector>

namespace monocle {
namespace {

namespace fs = std::filesystem;

constexpr int width = 160;
constexpr int height = 120;
constexpr double video_fps = 25.0;
constexpr int video_frames = 30;

class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "monocle-frames-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  TempDir(TempDir&&) = delete;
  TempDir& operator=(TempDir&&) = delete;
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  [[nodiscard]] fs::path operator/(const std::string& name) const { return path_ / name; }
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// A frame whose brightness encodes its index (survives lossy codecs), with a
// coloured bar so the gray plane differs from any single channel.
cv::Mat numbered_frame(int index) {
  cv::Mat frame(height, width, CV_8UC3, cv::Scalar::all(20 + 6 * index));
  cv::rectangle(frame, {10, 10, 40, 30}, cv::Scalar(255, 0, 0), cv::FILLED);
  return frame;
}

int index_of(const cv::Mat& gray) {
  const double level = cv::mean(gray(cv::Rect(80, 60, 60, 50)))[0];
  return static_cast<int>(std::lround((level - 20.0) / 6.0));
}

fs::path write_video(const TempDir& dir, const std::string& name, const char (&fourcc)[5],
                     int frames = video_frames) {
  fs::path file = dir / name;
  cv::VideoWriter writer(file.string(), cv::CAP_FFMPEG,
                         cv::VideoWriter::fourcc(fourcc[0], fourcc[1], fourcc[2], fourcc[3]),
                         video_fps, {width, height});
  if (!writer.isOpened()) throw std::runtime_error("cannot write " + file.string());
  for (int i = 0; i < frames; ++i) writer.write(numbered_frame(i));
  return file;
}

std::vector<CapturedFrame> read_all(FrameSource& source) {
  std::vector<CapturedFrame> frames;
  CapturedFrame frame;
  while (source.next(frame)) {
    CapturedFrame copy = frame;  // the source overwrites its buffers
    copy.image = frame.image.clone();
    copy.gray = frame.gray.clone();
    frames.push_back(std::move(copy));
  }
  EXPECT_FALSE(source.next(frame)) << "a finished source stays finished";
  return frames;
}

std::string error_text(const SourceOptions& options) {
  try {
    (void)open_frame_source(options);
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no InputError for " << options.source;
  return {};
}

// Options a test sets by name; designated initializers would trip
// -Wmissing-field-initializers for every field left out.
class Options {
 public:
  explicit Options(std::string source) { value_.source = std::move(source); }
  Options& fps(double fps) {
    value_.fps = fps;
    return *this;
  }
  Options& imu(const fs::path& file) {
    value_.imu = file;
    return *this;
  }
  Options& pitch(float pitch_deg) {
    value_.fixed_pitch_deg = pitch_deg;
    return *this;
  }
  Options& realtime() {
    value_.realtime = true;
    return *this;
  }
  Options& skip_bad_frames() {
    value_.skip_bad_frames = true;
    return *this;
  }
  operator const SourceOptions&() const { return value_; }  // NOLINT: implicit on purpose

 private:
  SourceOptions value_;
};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// ---- classification -------------------------------------------------------

TEST(ClassifySource, ByTextThenByPath) {
  const TempDir dir;
  EXPECT_EQ(classify_source("0"), SourceKind::camera);
  EXPECT_EQ(classify_source("12"), SourceKind::camera);
  EXPECT_EQ(classify_source("/dev/video2"), SourceKind::camera);
  EXPECT_EQ(classify_source("videotestsrc ! appsink"), SourceKind::pipeline_or_url);
  EXPECT_EQ(classify_source("udp://127.0.0.1:5000"), SourceKind::pipeline_or_url);
  EXPECT_EQ(classify_source("rtsp://cam.local/stream"), SourceKind::pipeline_or_url);
  EXPECT_EQ(classify_source(dir.path().string()), SourceKind::image_folder);
  EXPECT_EQ(classify_source((dir / "clip.mp4").string()), SourceKind::video_file);
  EXPECT_EQ(classify_source("./0"), SourceKind::video_file);
}

// ---- video files ----------------------------------------------------------

struct Container {
  const char* name;
  char fourcc[5];
};

class VideoFile : public testing::TestWithParam<Container> {};

TEST_P(VideoFile, FramesSizesTimestampsAndGray) {
  const TempDir dir;
  const fs::path file = write_video(dir, GetParam().name, GetParam().fourcc);
  const auto source = open_frame_source(Options(file.string()));
  EXPECT_EQ(source->kind(), SourceKind::video_file);
  EXPECT_DOUBLE_EQ(source->nominal_fps(), video_fps);
  EXPECT_EQ(source->expected_frames(), static_cast<uint64_t>(video_frames));  // for progress

  const std::vector<CapturedFrame> frames = read_all(*source);
  ASSERT_EQ(frames.size(), static_cast<size_t>(video_frames));
  EXPECT_FALSE(source->failure().has_value());
  for (size_t i = 0; i < frames.size(); ++i) {
    const CapturedFrame& frame = frames[i];
    EXPECT_EQ(frame.sequence, i);
    EXPECT_EQ(frame.image.size(), cv::Size(width, height));
    EXPECT_EQ(frame.image.type(), CV_8UC3);
    ASSERT_EQ(frame.gray.type(), CV_8UC1);
    ASSERT_EQ(frame.gray.size(), frame.image.size());
    cv::Mat expected_gray;
    cv::cvtColor(frame.image, expected_gray, cv::COLOR_BGR2GRAY);
    EXPECT_EQ(cv::norm(frame.gray, expected_gray, cv::NORM_INF), 0.0);
    EXPECT_EQ(index_of(frame.gray), static_cast<int>(i)) << "frames in order";
    EXPECT_NEAR(frame.timestamp_s, static_cast<double>(i) / video_fps, 0.25 / video_fps);
    if (i > 0) {
      EXPECT_GT(frame.timestamp_s, frames[i - 1].timestamp_s);
    }
    EXPECT_FALSE(frame.orientation.has_value());
  }
  EXPECT_EQ(frames.front().timestamp_s, 0.0);
}

TEST_P(VideoFile, ReusesItsBuffers) {
  const TempDir dir;
  const fs::path file = write_video(dir, GetParam().name, GetParam().fourcc);
  const auto source = open_frame_source(Options(file.string()));
  CapturedFrame frame;
  ASSERT_TRUE(source->next(frame));
  const uchar* const image_data = frame.image.data;
  const uchar* const gray_data = frame.gray.data;
  while (source->next(frame)) {
    ASSERT_EQ(frame.image.data, image_data) << "frame " << frame.sequence;
    ASSERT_EQ(frame.gray.data, gray_data) << "frame " << frame.sequence;
  }
}

TEST_P(VideoFile, FpsOptionOverridesContainerTiming) {
  const TempDir dir;
  const fs::path file = write_video(dir, GetParam().name, GetParam().fourcc);
  const auto source = open_frame_source(Options(file.string()).fps(5.0));
  EXPECT_DOUBLE_EQ(source->nominal_fps(), 5.0);
  const std::vector<CapturedFrame> frames = read_all(*source);
  ASSERT_EQ(frames.size(), static_cast<size_t>(video_frames));
  for (size_t i = 0; i < frames.size(); ++i) {
    EXPECT_DOUBLE_EQ(frames[i].timestamp_s, static_cast<double>(i) / 5.0);
  }
}

TEST_P(VideoFile, DescribeNamesPathSizeRateAndBackend) {
  const TempDir dir;
  const fs::path file = write_video(dir, GetParam().name, GetParam().fourcc);
  const std::string text = open_frame_source(Options(file.string()))->describe();
  EXPECT_EQ(text, "video file " + file.string() + " (160x120, 25 fps, FFMPEG)");
}

// Cut in half: the container may not open at all (mp4 keeps its index at the
// end) or play until the cut (avi); either way no crash and a clear outcome.
TEST_P(VideoFile, TruncatedFileOpensOrErrorsCleanly) {
  const TempDir dir;
  const fs::path file = write_video(dir, GetParam().name, GetParam().fourcc);
  fs::resize_file(file, fs::file_size(file) / 2);
  std::unique_ptr<FrameSource> source;
  try {
    source = open_frame_source(Options(file.string()));
  } catch (const InputError& error) {
    EXPECT_TRUE(contains(error.what(), file.string())) << error.what();
    return;
  }
  const std::vector<CapturedFrame> frames = read_all(*source);
  EXPECT_LT(frames.size(), static_cast<size_t>(video_frames));
  ASSERT_TRUE(source->failure().has_value()) << "a file cut short is reported, not a clean end";
  EXPECT_TRUE(contains(*source->failure(), file.string())) << *source->failure();
  for (const CapturedFrame& frame : frames) {
    EXPECT_EQ(frame.gray.size(), cv::Size(width, height));
  }
}

INSTANTIATE_TEST_SUITE_P(Containers, VideoFile,
                         testing::Values(Container{"clip.avi", "MJPG"},
                                         Container{"clip.mp4", "mp4v"}),
                         [](const auto& test_info) { return std::string(test_info.param.fourcc); });

TEST(VideoFileErrors, MissingPathIsNamed) {
  const std::string text = error_text(Options("/nonexistent/monocle/clip.mp4"));
  EXPECT_TRUE(contains(text, "/nonexistent/monocle/clip.mp4")) << text;
  EXPECT_TRUE(contains(text, "not found")) << text;
}

TEST(VideoFileErrors, UndecodableFileSuggestsCheckingTheCodec) {
  const TempDir dir;
  const fs::path file = dir / "notes.mp4";
  std::ofstream(file) << "this is not a video\n";
  const std::string text = error_text(Options(file.string()));
  EXPECT_TRUE(contains(text, file.string())) << text;
  EXPECT_TRUE(contains(text, "codec")) << text;
}

TEST(VideoFileErrors, NonPositiveFpsIsRejected) {
  const TempDir dir;
  const fs::path file = write_video(dir, "clip.avi", "MJPG", 2);
  EXPECT_TRUE(contains(error_text(Options(file.string()).fps(0.0)), "--fps"));
  EXPECT_TRUE(contains(error_text(Options(file.string()).fps(-3.0)), "--fps"));
}

TEST(VideoFileErrors, EmptySourceSaysWhatToPass) {
  EXPECT_TRUE(contains(error_text(Options("")), "camera index"));
}

// ---- orientation and pacing ----------------------------------------------

TEST(SourceOrientation, FixedPitchHasZeroRoll) {
  const TempDir dir;
  const fs::path file = write_video(dir, "clip.avi", "MJPG", 3);
  const auto source = open_frame_source(Options(file.string()).pitch(-30.0F));
  for (const CapturedFrame& frame : read_all(*source)) {
    ASSERT_TRUE(frame.orientation.has_value());
    EXPECT_FLOAT_EQ(frame.orientation->pitch_deg, -30.0F);
    EXPECT_FLOAT_EQ(frame.orientation->roll_deg, 0.0F);
  }
}

TEST(SourceOrientation, ImuTrackIsInterpolatedToFrameTimes) {
  const TempDir dir;
  const fs::path file = write_video(dir, "clip.avi", "MJPG", 5);
  const fs::path imu = dir / "imu.csv";
  std::ofstream(imu) << "t,pitch_deg,roll_deg\n0,0,0\n1,-50,10\n";
  const auto source = open_frame_source(Options(file.string()).fps(10.0).imu(imu).pitch(5.0F));
  const std::vector<CapturedFrame> frames = read_all(*source);
  ASSERT_EQ(frames.size(), 5U);
  for (const CapturedFrame& frame : frames) {
    ASSERT_TRUE(frame.orientation.has_value());
    EXPECT_NEAR(frame.orientation->pitch_deg, -50.0 * frame.timestamp_s, 1e-4);
    EXPECT_NEAR(frame.orientation->roll_deg, 10.0 * frame.timestamp_s, 1e-4);
  }
  EXPECT_NEAR(frames[3].orientation->pitch_deg, -15.0, 1e-4);
}

TEST(SourceOrientation, MalformedImuFailsBeforeTheVideoOpens) {
  const TempDir dir;
  const fs::path imu = dir / "imu.csv";
  std::ofstream(imu) << "t,pitch_deg,roll_deg\n0,level,0\n";
  const std::string text = error_text(Options("/nonexistent/clip.mp4").imu(imu));
  EXPECT_TRUE(contains(text, imu.string() + ":2:3:")) << text;
}

TEST(SourcePacing, RealtimeKeepsFramesAndTimestamps) {
  const TempDir dir;
  const fs::path file = write_video(dir, "clip.avi", "MJPG", 4);
  // 50 ms a frame: a frame is dropped only when the reader is 100 ms late.
  const auto source = open_frame_source(Options(file.string()).fps(20.0).realtime());
  const std::vector<CapturedFrame> frames = read_all(*source);
  ASSERT_EQ(frames.size(), 4U);
  EXPECT_EQ(source->dropped_frames(), 0U);
  for (size_t i = 0; i < frames.size(); ++i) {
    EXPECT_DOUBLE_EQ(frames[i].timestamp_s, static_cast<double>(i) / 20.0);
    EXPECT_EQ(index_of(frames[i].gray), static_cast<int>(i));
  }
}

// What a reader slower than the source gets: the frames it takes, in order,
// each the one its number says; the others dropped and counted.
struct SlowRead {
  std::vector<uint64_t> sequences;
  bool pictures_match_numbers = true;  // index_of(gray) == sequence (numbered_frame clips)
};

SlowRead read_slowly(FrameSource& source, std::chrono::milliseconds per_frame,
                     bool numbered_pictures) {
  SlowRead read;
  CapturedFrame frame;
  while (source.next(frame)) {
    read.sequences.push_back(frame.sequence);
    if (numbered_pictures && index_of(frame.gray) != static_cast<int>(frame.sequence)) {
      read.pictures_match_numbers = false;
    }
    EXPECT_LE(frame.captured_at, std::chrono::steady_clock::now());
    std::this_thread::sleep_for(per_frame);
  }
  return read;
}

void expect_increasing(const std::vector<uint64_t>& sequences) {
  for (size_t i = 1; i < sequences.size(); ++i) EXPECT_GT(sequences[i], sequences[i - 1]);
}

TEST(SourcePacing, RealtimeFileDropsTheFramesWhoseTimeHasPassed) {
  const TempDir dir;
  const fs::path file = write_video(dir, "clip.avi", "MJPG", 30);
  // 5 ms a frame, read every 20 ms or more: at least one frame is stale at every read.
  const auto source = open_frame_source(Options(file.string()).fps(200.0).realtime());
  const SlowRead read = read_slowly(*source, std::chrono::milliseconds(20), true);
  EXPECT_GT(source->dropped_frames(), 0U);
  EXPECT_EQ(read.sequences.size() + source->dropped_frames(), 30U)
      << "every frame of the file is either delivered or counted as dropped";
  expect_increasing(read.sequences);
  EXPECT_TRUE(read.pictures_match_numbers) << "a skipped frame still advances the numbering";
  EXPECT_FALSE(source->failure().has_value());
}

// A file read slower than it plays: at a million frames a second, passing
// over one frame (grabbing it) takes longer than a frame period, so
// skipping can never catch up. The pacer used to skip to the end and deliver
// the first frame alone; now each read passes over at most the frames it
// can afford and takes the next, so the run still decides on a good share
// of the frames, each counted as delivered or dropped.
TEST(SourcePacing, RealtimeFileSlowerThanItsRateStillDeliversFrames) {
  const TempDir dir;
  const fs::path file = write_video(dir, "clip.avi", "MJPG", 30);
  const auto source = open_frame_source(Options(file.string()).fps(1e6).realtime());
  const SlowRead read = read_slowly(*source, std::chrono::milliseconds(0), true);
  EXPECT_GE(read.sequences.size(), 15U) << "at least every other frame is delivered";
  EXPECT_EQ(read.sequences.size() + source->dropped_frames(), 30U)
      << "every frame of the file is either delivered or counted as dropped";
  expect_increasing(read.sequences);
  EXPECT_TRUE(read.pictures_match_numbers);
  EXPECT_FALSE(source->failure().has_value());
}

TEST(SourcePacing, FileWithoutRealtimeIsNeverDropped) {
  const TempDir dir;
  const fs::path file = write_video(dir, "clip.avi", "MJPG", 6);
  const auto source = open_frame_source(Options(file.string()).fps(200.0));
  const SlowRead read = read_slowly(*source, std::chrono::milliseconds(20), true);
  EXPECT_EQ(read.sequences, (std::vector<uint64_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(source->dropped_frames(), 0U);
}

// ---- image folders --------------------------------------------------------

void write_gray_image(const fs::path& file, int index) {
  cv::imwrite(file.string(), cv::Mat(height, width, CV_8UC1, cv::Scalar::all(20 + 6 * index)));
}

TEST(ImageFolder, NaturalOrderIgnoringOtherFiles) {
  const TempDir dir;
  // Written out of order; natural order is 1, 2, 10, 11, img20.
  write_gray_image(dir / "10.png", 2);
  write_gray_image(dir / "2.png", 1);
  write_gray_image(dir / "1.png", 0);
  write_gray_image(dir / "11.PNG", 3);
  cv::imwrite((dir / "img20.jpg").string(), numbered_frame(4));
  write_gray_image(dir / ".hidden.png", 9);
  std::ofstream(dir / "labels.csv") << "frame,obstacle\n";
  std::ofstream(dir / "README") << "not an image\n";
  fs::create_directory(dir / "sub.png");

  const auto source = open_frame_source(Options(dir.path().string()).fps(10.0));
  EXPECT_EQ(source->kind(), SourceKind::image_folder);
  EXPECT_EQ(source->describe(),
            "image folder " + dir.path().string() + " (5 images, 160x120, 10 fps)");
  EXPECT_EQ(source->expected_frames(), 5U);
  const std::vector<CapturedFrame> frames = read_all(*source);
  ASSERT_EQ(frames.size(), 5U);
  EXPECT_FALSE(source->failure().has_value());
  for (size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].sequence, i);
    EXPECT_EQ(index_of(frames[i].gray), static_cast<int>(i));
    EXPECT_DOUBLE_EQ(frames[i].timestamp_s, static_cast<double>(i) / 10.0);
  }
  EXPECT_EQ(frames[0].image.type(), CV_8UC1) << "gray images stay gray";
  EXPECT_EQ(frames[4].image.type(), CV_8UC3);
  EXPECT_EQ(frames[4].gray.type(), CV_8UC1);
}

TEST(ImageFolder, ConvertsSixteenBitAndAlphaToEightBit) {
  const TempDir dir;
  cv::imwrite((dir / "0.png").string(), cv::Mat(height, width, CV_16UC1, cv::Scalar::all(65535)));
  cv::imwrite((dir / "1.png").string(),
              cv::Mat(height, width, CV_8UC4, cv::Scalar(0, 0, 255, 128)));
  const auto source = open_frame_source(Options(dir.path().string()).fps(1.0));
  const std::vector<CapturedFrame> frames = read_all(*source);
  ASSERT_EQ(frames.size(), 2U);
  EXPECT_EQ(frames[0].image.type(), CV_8UC1);
  EXPECT_EQ(frames[0].gray.at<uchar>(0, 0), 255);
  EXPECT_EQ(frames[1].image.type(), CV_8UC3);
  EXPECT_EQ(frames[1].image.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(frames[1].gray.type(), CV_8UC1);
  EXPECT_EQ(frames[1].gray.at<uchar>(0, 0), 76);  // 0.299 * 255, red only
}

TEST(ImageFolder, ReusesItsBuffers) {
  const TempDir dir;
  for (int i = 0; i < 4; ++i) {
    cv::imwrite((dir / (std::to_string(i) + ".png")).string(), numbered_frame(i));
  }
  const auto source = open_frame_source(Options(dir.path().string()).fps(10.0));
  CapturedFrame frame;
  ASSERT_TRUE(source->next(frame));
  const uchar* const image_data = frame.image.data;
  const uchar* const gray_data = frame.gray.data;
  int count = 1;
  while (source->next(frame)) {
    ++count;
    EXPECT_EQ(frame.image.data, image_data);
    EXPECT_EQ(frame.gray.data, gray_data);
  }
  EXPECT_EQ(count, 4);
}

TEST(ImageFolder, MissingFpsTellsToPassIt) {
  const TempDir dir;
  write_gray_image(dir / "0.png", 0);
  const std::string text = error_text(Options(dir.path().string()));
  EXPECT_TRUE(contains(text, dir.path().string())) << text;
  EXPECT_TRUE(contains(text, "--fps")) << text;
}

TEST(ImageFolder, EmptyFolderIsAnError) {
  const TempDir dir;
  std::ofstream(dir / "notes.txt") << "nothing to see\n";
  const std::string text = error_text(Options(dir.path().string()).fps(10.0));
  EXPECT_TRUE(contains(text, dir.path().string())) << text;
  EXPECT_TRUE(contains(text, "no images")) << text;
}

TEST(ImageFolder, UndecodableImageEndsTheStreamNamingIt) {
  const TempDir dir;
  write_gray_image(dir / "0.png", 0);
  write_gray_image(dir / "1.png", 1);
  std::ofstream(dir / "2.png") << "not a png";
  write_gray_image(dir / "3.png", 3);
  const auto source = open_frame_source(Options(dir.path().string()).fps(10.0));
  EXPECT_EQ(read_all(*source).size(), 2U) << "stops at the bad image, never skips it";
  ASSERT_TRUE(source->failure().has_value());
  EXPECT_TRUE(contains(*source->failure(), (dir / "2.png").string())) << *source->failure();
}

// The PNG signature, then bytes that are no PNG chunk: OpenCV finds its PNG
// decoder by the signature, whose header read then fails.
void write_png_with_garbage_body(const fs::path& file) {
  std::ofstream(file, std::ios::binary) << "\x89PNG\r\n\x1a\n" << std::string(200, 'x');
}

TEST(ImageFolder, PngWithAValidSignatureAndAGarbageBodyEndsTheStreamNotRepeatsAFrame) {
  const TempDir dir;
  write_gray_image(dir / "0.png", 0);
  write_gray_image(dir / "1.png", 1);
  write_png_with_garbage_body(dir / "2.png");
  write_gray_image(dir / "3.png", 3);
  const auto source = open_frame_source(Options(dir.path().string()).fps(10.0));
  const std::vector<CapturedFrame> frames = read_all(*source);
  ASSERT_EQ(frames.size(), 2U) << "the previous frame came out again";
  ASSERT_TRUE(source->failure().has_value());
  EXPECT_TRUE(contains(*source->failure(), (dir / "2.png").string())) << *source->failure();
  EXPECT_TRUE(contains(*source->failure(), "--skip-bad-frames")) << *source->failure();
}

TEST(ImageFolder, SkipBadFramesLeavesBadImagesOutKeepingFrameNumbers) {
  const TempDir dir;
  write_png_with_garbage_body(dir / "0.png");
  write_gray_image(dir / "1.png", 1);
  write_png_with_garbage_body(dir / "2.png");
  std::ofstream(dir / "3.png") << "not a png";
  write_gray_image(dir / "4.png", 4);
  const auto source = open_frame_source(Options(dir.path().string()).fps(10.0).skip_bad_frames());
  const std::vector<CapturedFrame> frames = read_all(*source);
  ASSERT_EQ(frames.size(), 2U);
  EXPECT_FALSE(source->failure().has_value());
  EXPECT_EQ(source->skipped_frames(), 3U);
  EXPECT_EQ(frames[0].sequence, 1U);
  EXPECT_EQ(frames[1].sequence, 4U);
  EXPECT_DOUBLE_EQ(frames[1].timestamp_s, 0.4);
  EXPECT_EQ(index_of(frames[0].gray), 1);
  EXPECT_EQ(index_of(frames[1].gray), 4);
}

TEST(ImageFolder, UndecodableFirstImageIsAnInputError) {
  const TempDir dir;
  std::ofstream(dir / "0.jpg") << "not a jpeg";
  const std::string text = error_text(Options(dir.path().string()).fps(10.0));
  EXPECT_TRUE(contains(text, (dir / "0.jpg").string())) << text;
}

TEST(ImageFolder, SizeChangeEndsTheStreamNamingTheImage) {
  const TempDir dir;
  write_gray_image(dir / "0.png", 0);
  cv::imwrite((dir / "1.png").string(), cv::Mat(60, 80, CV_8UC1, cv::Scalar::all(0)));
  const auto source = open_frame_source(Options(dir.path().string()).fps(10.0));
  EXPECT_EQ(read_all(*source).size(), 1U);
  ASSERT_TRUE(source->failure().has_value());
  EXPECT_TRUE(contains(*source->failure(), (dir / "1.png").string())) << *source->failure();
  EXPECT_TRUE(contains(*source->failure(), "80x60")) << *source->failure();
}

// ---- live sources ---------------------------------------------------------

void expect_clock_timestamps(const std::vector<CapturedFrame>& frames) {
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames.front().timestamp_s, 0.0);
  for (size_t i = 1; i < frames.size(); ++i) {
    EXPECT_GE(frames[i].timestamp_s, frames[i - 1].timestamp_s);
    EXPECT_EQ(frames[i].sequence, i);
  }
}

// GStreamer and its base plugins (videotestsrc, appsink) are build and test
// dependencies (tools/install-deps.sh): these tests do not skip.
TEST(LiveSource, GStreamerPipelineYieldsItsBuffers) {
  const std::string pipeline =
      "videotestsrc num-buffers=10 ! video/x-raw,width=160,height=120 ! videoconvert ! appsink";
  const std::unique_ptr<FrameSource> source = open_frame_source(Options(pipeline));
  EXPECT_EQ(source->kind(), SourceKind::pipeline_or_url);
  const std::vector<CapturedFrame> frames = read_all(*source);
  EXPECT_EQ(frames.size(), 10U);
  expect_clock_timestamps(frames);
  EXPECT_EQ(frames.front().gray.size(), cv::Size(160, 120));
  EXPECT_FALSE(source->failure().has_value()) << "EOS is an end, not a failure";
}

// A live pipeline is never held back: appsink keeps the latest buffer, the
// ones the reader was too slow for are counted and their numbers missing.
TEST(LiveSource, LivePipelineDropsWhatASlowReaderCannotTake) {
  const std::string pipeline =
      "videotestsrc is-live=true num-buffers=40 ! "
      "video/x-raw,format=BGR,width=64,height=48,framerate=200/1 ! appsink";
  const std::unique_ptr<FrameSource> source = open_frame_source(Options(pipeline));
  EXPECT_TRUE(contains(source->describe(), "latest frame wins")) << source->describe();
  const SlowRead read = read_slowly(*source, std::chrono::milliseconds(20), false);
  EXPECT_GT(source->dropped_frames(), 0U);
  EXPECT_EQ(read.sequences.size() + source->dropped_frames(), 40U);
  ASSERT_FALSE(read.sequences.empty());
  EXPECT_EQ(read.sequences.back(), 39U) << "the last buffer is delivered";
  expect_increasing(read.sequences);
  EXPECT_FALSE(source->failure().has_value());
}

// One that is not live (a file, a generator) waits for the reader instead.
TEST(LiveSource, PipelineThatIsNotLiveIsHeldBackNotDropped) {
  const std::string pipeline =
      "videotestsrc num-buffers=8 ! video/x-raw,format=BGR,width=64,height=48,framerate=200/1 ! "
      "appsink";
  const std::unique_ptr<FrameSource> source = open_frame_source(Options(pipeline));
  EXPECT_FALSE(contains(source->describe(), "latest frame wins")) << source->describe();
  const SlowRead read = read_slowly(*source, std::chrono::milliseconds(20), false);
  EXPECT_EQ(read.sequences, (std::vector<uint64_t>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(source->dropped_frames(), 0U);
}

TEST(LiveSource, GStreamerErrorMidStreamIsAFailureNamingTheElement) {
  // identity (GStreamer core) fails its 11th buffer; videotestsrc then sends
  // the end of stream that OpenCV's backend took for a clean end.
  const std::string pipeline =
      "videotestsrc num-buffers=30 ! video/x-raw,format=BGR,width=64,height=48 ! identity "
      "name=breaker error-after=10 ! appsink";
  const std::unique_ptr<FrameSource> source = open_frame_source(Options(pipeline));
  const std::vector<CapturedFrame> frames = read_all(*source);
  EXPECT_LE(frames.size(), 10U);
  EXPECT_GE(frames.size(), 1U);
  ASSERT_TRUE(source->failure().has_value()) << "an element's error is not an end of stream";
  EXPECT_TRUE(contains(*source->failure(), "element 'breaker'")) << *source->failure();
  EXPECT_TRUE(contains(*source->failure(), "Failed after iterations as requested"))
      << *source->failure();
}

TEST(LiveSource, PipelineThatDoesNotParseOrHasNoAppsinkIsNamed) {
  const std::string unknown = error_text(Options("nosuchelement ! appsink"));
  EXPECT_TRUE(contains(unknown, "nosuchelement ! appsink: error: the pipeline does not parse"))
      << unknown;
  const std::string no_sink = error_text(Options("videotestsrc num-buffers=1 ! fakesink"));
  EXPECT_TRUE(contains(no_sink, "the pipeline has no appsink")) << no_sink;
}

// A file:// URL takes the live path (clock time, no container timing), so
// stream behaviour is tested without a camera or a sender.
TEST(LiveSource, StreamUrlIsTimedByTheClockAndEndsCleanly) {
  const TempDir dir;
  const fs::path file = write_video(dir, "clip.avi", "MJPG", 6);
  const auto source = open_frame_source(Options("file://" + file.string()));
  EXPECT_EQ(source->kind(), SourceKind::pipeline_or_url);
  EXPECT_TRUE(contains(source->describe(), "network stream file://")) << source->describe();
  EXPECT_FALSE(source->expected_frames().has_value()) << "a stream has no end to count down to";
  const std::vector<CapturedFrame> frames = read_all(*source);
  EXPECT_EQ(frames.size(), 6U);
  expect_clock_timestamps(frames);
  EXPECT_FALSE(source->failure().has_value());
}

TEST(LiveSource, MissingCameraDeviceIsNamed) {
  const std::string text = error_text(Options("/dev/video97"));
  EXPECT_TRUE(contains(text, "/dev/video97")) << text;
  EXPECT_TRUE(contains(text, "not found")) << text;
}

TEST(LiveSource, UnreachableStreamIsNamed) {
  const std::string text = error_text(Options("file:///nonexistent/monocle/stream.ts"));
  EXPECT_TRUE(contains(text, "/nonexistent/monocle/stream.ts")) << text;
}

// ---- real clips -----------------------------------------------------------

fs::path shared_data(const std::string& relative) {
  return fs::path(MONOCLE_SHARED_DATA_DIR) / relative;
}

TEST(RealClips, CastleSimuFramesAtTenFps) {
  const fs::path folder = shared_data("castle_simu/frames");
  if (!fs::is_directory(folder)) GTEST_SKIP() << folder << " not present";
  const auto source = open_frame_source(Options(folder.string()).fps(10.0));
  CapturedFrame frame;
  uint64_t count = 0;
  double last_t = 0.0;
  while (source->next(frame)) {
    ++count;
    last_t = frame.timestamp_s;
    ASSERT_EQ(frame.gray.size(), cv::Size(640, 480));
    ASSERT_EQ(frame.gray.type(), CV_8UC1);
  }
  EXPECT_EQ(count, 40U);
  EXPECT_DOUBLE_EQ(last_t, 3.9);
  EXPECT_FALSE(source->failure().has_value());
}

TEST(RealClips, CupMp4Has217Frames) {
  const fs::path file = shared_data("cup_plain_wall/cup.mp4");
  if (!fs::exists(file)) GTEST_SKIP() << file << " not present";
  const auto source = open_frame_source(Options(file.string()));
  CapturedFrame frame;
  uint64_t count = 0;
  double last_t = -1.0;
  while (source->next(frame)) {
    ++count;
    ASSERT_GT(frame.timestamp_s, last_t) << "frame " << frame.sequence;
    last_t = frame.timestamp_s;
    ASSERT_EQ(frame.gray.size(), cv::Size(640, 480));
  }
  EXPECT_EQ(count, 217U);
  EXPECT_FALSE(source->failure().has_value());
}

}  // namespace
}  // namespace monocle
