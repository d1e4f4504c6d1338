// Bad media, sidecars and options through the real binary, one row a case:
// the files the test writes, the arguments, the exit code (2: refused before
// the first frame; 1: the input broke off during the run) and what the
// message must say (the file, the line, what to do). Rows that run frames
// also check that what was written so far is there and valid.
#include "host_process.hpp"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <fstream>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using monocle::test::HostRun;
using monocle::test::run_host;
using monocle::test::TempDir;
using monocle::test::write_text;

struct File {
  std::string name;  // under the test's folder
  std::string text;
};

struct BadInput {
  std::string name;
  // frames/ of the row: one image a character, '.' a good PNG, 'x' a PNG
  // whose body after the signature is garbage.
  std::string frames = "....";
  std::vector<File> files;
  std::vector<std::string> args;  // after `run --config ... --source SOURCE [--fps 10]`
  int exit_code = 0;
  std::vector<std::string> messages;  // each must be in stderr; {dir} is the folder
  std::string source = "{dir}/frames";
  // Decision lines written (at least, at most), when the run got that far.
  std::optional<std::pair<size_t, size_t>> lines;
  std::vector<std::pair<std::string, nlohmann::json>> summary;  // fields of --summary
  size_t max_err_bytes = 4000;                                  // no input is echoed whole
  std::function<void(const fs::path&)> prepare;                 // writes what text files cannot be
};

// gtest names a failing row by this instead of dumping its bytes.
void PrintTo(const BadInput& row, std::ostream* out) {
  *out << row.name;
}

std::string with_dir(std::string text, const fs::path& dir) {
  const std::string marker = "{dir}";
  for (size_t at = text.find(marker); at != std::string::npos; at = text.find(marker, at)) {
    text.replace(at, marker.size(), dir.string());
    at += dir.string().size();
  }
  return text;
}

void write_frames(const fs::path& folder, const std::string& pattern) {
  fs::create_directories(folder);
  for (size_t i = 0; i < pattern.size(); ++i) {
    const fs::path file = folder / (std::to_string(i) + ".png");
    if (pattern[i] == 'x') {
      std::ofstream(file, std::ios::binary) << "\x89PNG\r\n\x1a\n" << std::string(200, 'x');
    } else {
      const cv::Mat image(48, 64, CV_8UC1, cv::Scalar::all(40 + 10 * static_cast<int>(i)));
      cv::imwrite(file.string(), image);
    }
  }
}

const std::string huge(1U << 20, '7');  // a 1 MiB "number"

// Designated initializers would trip -Wmissing-field-initializers for every
// field a row leaves out; these say what a row is instead.
BadInput row(std::string name, int exit_code, std::vector<std::string> args,
             std::vector<std::string> messages, std::vector<File> files = {}) {
  BadInput made;
  made.name = std::move(name);
  made.exit_code = exit_code;
  made.args = std::move(args);
  made.messages = std::move(messages);
  made.files = std::move(files);
  return made;
}

BadInput frames_row(BadInput made, std::string frames, size_t lines,
                    std::vector<std::pair<std::string, nlohmann::json>> summary) {
  made.frames = std::move(frames);
  made.lines = std::pair{lines, lines};
  made.summary = std::move(summary);
  return made;
}

// identity (GStreamer core) fails its 11th buffer: exit 1 with its message,
// the frames before it decided and written.
BadInput gstreamer_error_row() {
  BadInput made = row("gstreamer_error_mid_stream", 1, {},
                      {"GStreamer error after",
                       "element 'breaker': Failed after iterations as "
                       "requested"});
  made.source =
      "videotestsrc num-buffers=30 ! video/x-raw,format=BGR,width=64,height=48 ! identity "
      "name=breaker error-after=10 ! appsink";
  made.lines = std::pair{size_t{1}, size_t{10}};
  made.summary = {{"input_failed", true}};
  return made;
}

// The bundled sample (150 MJPEG frames) with 4000 bytes zeroed in its
// middle: FFmpeg drops the frame it cannot decode and OpenCV does not say.
BadInput damaged_video_row() {
  BadInput made = row("video_frame_damaged_mid_file", 0, {},
                      {"decoded 149 of the 150 frames the container announced: a frame may not "
                       "have decoded"});
  made.source = "{dir}/damaged.avi";
  made.lines = std::pair{size_t{149}, size_t{149}};
  made.summary = {{"input_failed", false}};
  made.prepare = [](const fs::path& dir) {
    fs::copy_file(fs::path(MONOCLE_SOURCE_DIR) / "tests/data/sample/video.avi",
                  dir / "damaged.avi");
    std::fstream file(dir / "damaged.avi", std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(static_cast<std::streamoff>(fs::file_size(dir / "damaged.avi") / 2));
    file << std::string(4000, '\0');
  };
  return made;
}

std::vector<BadInput> cases() {
  BadInput bad_first =
      row("bad_first_image", 2, {},
          {"{dir}/frames/0.png: error: first image is not a decodable image", "--skip-bad-frames"});
  bad_first.frames = "x...";
  return {
      row("pitch_nan", 2, {"--pitch", "nan"}, {"--pitch must be within -90..90 degrees"}),
      row("pitch_infinite", 2, {"--pitch", "inf"}, {"--pitch must be within -90..90 degrees"}),
      row("speed_nan", 2, {"--speed", "nan"}, {"--speed must be within -100..100 m/s"}),
      row("fps_infinite", 2, {"--fps", "inf"}, {"--fps must be within (0, 1000]"}),
      row("imu_is_a_folder", 2, {"--imu", "{dir}/frames"},
          {"{dir}/frames: error: is a directory, not an IMU file; give --imu the file itself"}),
      row("imu_nan_pitch", 2, {"--imu", "{dir}/imu.csv"},
          {"{dir}/imu.csv:3:5: error: pitch_deg is 'nan', not a finite number"},
          {{"imu.csv", "t,pitch_deg,roll_deg\n0,-10,0\n0.1,nan,0\n"}}),
      row("imu_infinite_time", 2, {"--imu", "{dir}/imu.csv"},
          {"{dir}/imu.csv:3:1: error: t is 'inf', not a finite number"},
          {{"imu.csv", "t,pitch_deg,roll_deg\n0,-10,0\ninf,-10,0\n"}}),
      row("odometry_infinite_speed", 2, {"--odometry", "{dir}/odometry.csv"},
          {"{dir}/odometry.csv:3:3: error: speed_mps is '-inf', not a finite number"},
          {{"odometry.csv", "t,speed_mps\n0,1\n1,-inf\n"}}),
      row("imu_huge_field_is_quoted_short", 2, {"--imu", "{dir}/imu.csv"},
          {"{dir}/imu.csv:2:3: error: pitch_deg is '" + huge.substr(0, 80) +
           "...' (1048576 bytes), not a finite number"},
          {{"imu.csv", "t,pitch_deg,roll_deg\n0," + huge + ",0\n"}}),
      row("camera_nan_height", 2, {"--camera", "{dir}/camera.yaml"},
          {"{dir}/camera.yaml:2:13: error:", "height_m"},
          {{"camera.yaml", "camera:\n  height_m: .nan\n  hfov_deg: 60\n"}}),
      row("camera_infinite_fov", 2, {"--camera", "{dir}/camera.yaml"},
          {"{dir}/camera.yaml:3:13: error:", "hfov_deg"},
          {{"camera.yaml", "camera:\n  height_m: 1\n  hfov_deg: .inf\n"}}),
      row("camera_huge_scalar_is_quoted_short", 2, {"--camera", "{dir}/camera.yaml"},
          {"{dir}/camera.yaml:2:13: error:", "hhh...' (900000 bytes)"},
          {{"camera.yaml",
            "camera:\n  height_m: '" + std::string(900000, 'h') + "'\n  hfov_deg: 60\n"}}),
      bad_first,
      frames_row(row("bad_image_mid_folder_ends_the_run", 1, {},
                     {"{dir}/frames/2.png: is not a decodable image", "(frame 2)",
                      "replace or remove the image, or pass --skip-bad-frames"}),
                 "..x.", 2, {{"input_failed", true}, {"frames", 2}, {"frames_skipped", 0}}),
      gstreamer_error_row(),
      damaged_video_row(),
      frames_row(row("bad_image_mid_folder_skipped", 0, {"--skip-bad-frames"},
                     {"{dir}/frames/2.png: is not a decodable image", "skipped"}),
                 "..x.", 3, {{"input_failed", false}, {"frames", 3}, {"frames_skipped", 1}}),
  };
}

class BadInputs : public testing::TestWithParam<BadInput> {};

TEST_P(BadInputs, ExitCodeAndMessage) {
  const BadInput& row = GetParam();
  const TempDir dir;
  write_frames(dir / "frames", row.frames);
  for (const File& file : row.files) write_text(dir / file.name, file.text);
  if (row.prepare) row.prepare(dir.path());
  std::vector<std::string> args{"run",
                                "--config",
                                std::string(MONOCLE_SOURCE_DIR) + "/config/ontology.yaml",
                                "--plugin-path",
                                MONOCLE_PLUGIN_DIR,
                                "--source",
                                with_dir(row.source, dir.path()),
                                "--out",
                                (dir / "decisions.jsonl").string(),
                                "--summary",
                                (dir / "summary.json").string(),
                                "--log-level",
                                "warn"};
  for (const std::string& arg : row.args) args.push_back(with_dir(arg, dir.path()));
  // The folder's rate, unless the row's case is a bad one or the source a file.
  if (std::find(row.args.begin(), row.args.end(), "--fps") == row.args.end() &&
      row.source == "{dir}/frames") {
    args.insert(args.end(), {"--fps", "10"});
  }
  const HostRun run = run_host(args);
  EXPECT_EQ(run.exit_code, row.exit_code) << run.err;
  for (const std::string& message : row.messages) {
    EXPECT_NE(run.err.find(with_dir(message, dir.path())), std::string::npos)
        << "missing: " << with_dir(message, dir.path()) << "\nstderr: " << run.err.substr(0, 2000);
  }
  EXPECT_LE(run.err.size(), row.max_err_bytes) << "input echoed whole? " << run.err.substr(0, 400);
  if (row.lines) {
    // read_json_lines fails the test on a line that does not parse.
    const size_t written = monocle::test::read_json_lines(dir / "decisions.jsonl").size();
    EXPECT_GE(written, row.lines->first);
    EXPECT_LE(written, row.lines->second);
  }
  if (!row.summary.empty()) {
    const nlohmann::json summary = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
    for (const auto& [key, value] : row.summary) EXPECT_EQ(summary[key], value) << key;
  }
}

INSTANTIATE_TEST_SUITE_P(Table, BadInputs, testing::ValuesIn(cases()),
                         [](const auto& test_info) { return test_info.param.name; });

}  // namespace
