// Manifest and labels files: good ones read, bad ones rejected with file:line.
#include "host_process.hpp"

#include <monocle/base/diagnostics.hpp>
#include <monocle/eval/labels.hpp>
#include <monocle/eval/manifest.hpp>

#include <gtest/gtest.h>

namespace {

using monocle::test::TempDir;
using monocle::test::write_text;

std::string error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const monocle::InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(EvalManifest, ResolvesPathsAgainstTheManifestFolder) {
  const TempDir dir;
  write_text(dir / "m.yaml",
             "clips:\n  - name: a\n    source: clips/a.avi\n    labels: /abs/labels.csv\n"
             "    fps: 12.5\n    pitch: -45\n");
  const auto manifest = monocle::read_manifest(dir / "m.yaml");
  ASSERT_EQ(manifest.clips.size(), 1U);
  EXPECT_EQ(manifest.clips[0].source, dir.path() / "clips/a.avi");
  EXPECT_EQ(*manifest.clips[0].labels, "/abs/labels.csv");
  EXPECT_DOUBLE_EQ(*manifest.clips[0].fps, 12.5);
  EXPECT_FLOAT_EQ(*manifest.clips[0].pitch_deg, -45.0F);
  EXPECT_EQ(manifest.clips[0].line, 2);
}

TEST(EvalManifest, ErrorsNameFileAndLine) {
  const TempDir dir;
  const auto file = (dir / "m.yaml").string();
  write_text(
      dir / "m.yaml",
      "clips:\n  - name: a\n    source: a.avi\n  - name: a\n    source: b.avi\n    speed: 3\n"
      "  - name: c\n    fps: -1\n    source: c.avi\n  - name: a\n    source: d.avi\n");
  const std::string text = error_of([&] { monocle::read_manifest(dir / "m.yaml"); });
  EXPECT_NE(text.find(file + ":6:5: error: unknown clip key 'speed'"), std::string::npos) << text;
  EXPECT_NE(text.find(file + ":10:5: error: clip name 'a' is used twice"), std::string::npos)
      << text;
  EXPECT_NE(text.find(file + ":8:10: error: 'fps' must be a number within 0.01..1000"),
            std::string::npos)
      << text;
}

TEST(EvalManifest, MissingSourceAndBadYamlAreErrors) {
  const TempDir dir;
  write_text(dir / "m.yaml", "clips:\n  - name: a\n");
  EXPECT_NE(error_of([&] {
              monocle::read_manifest(dir / "m.yaml");
            }).find(":2:5: error: clip 'a' has no 'source'"),
            std::string::npos);
  write_text(dir / "bad.yaml", "clips:\n  - name: [a\n");
  EXPECT_NE(error_of([&] { monocle::read_manifest(dir / "bad.yaml"); }).find("not valid YAML"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              monocle::read_manifest(dir / "absent.yaml");
            }).find("manifest file not found; check the path given to --manifest"),
            std::string::npos);
}

// Bounded inputs: a manifest or a labels file that is not a regular file, or
// is too large, is refused before any parser sees it.
TEST(EvalManifest, NonRegularOrHugeInputsAreRefusedBeforeParsing) {
  const TempDir dir;
  std::filesystem::create_directories(dir / "folder.yaml");
  EXPECT_NE(error_of([&] { monocle::read_manifest(dir / "folder.yaml"); }).find("manifest"),
            std::string::npos);
  EXPECT_NE(error_of([&] { monocle::read_manifest("/dev/zero"); }).find("/dev/zero"),
            std::string::npos);
  write_text(dir / "huge.yaml", "clips:\n" + std::string(2U << 20, '#') + "\n");
  EXPECT_NE(error_of([&] { monocle::read_manifest(dir / "huge.yaml"); }).find("huge.yaml"),
            std::string::npos);
  EXPECT_NE(error_of([&] { monocle::read_labels("/dev/zero"); }).find("labels"), std::string::npos);
  std::filesystem::create_directories(dir / "labels.csv");
  EXPECT_NE(error_of([&] { monocle::read_labels(dir / "labels.csv"); }).find("labels"),
            std::string::npos);
}

TEST(EvalManifest, CameraSidecarIsAnOptionalPathResolvedLikeTheOthers) {
  const TempDir dir;
  std::filesystem::create_directories(dir / "sub");
  write_text(dir / "sub/m.yaml",
             "clips:\n"
             "  - name: a\n    source: a.avi\n    camera: ../scenarios/a/camera.yaml\n"
             "  - name: b\n    source: b.avi\n    camera: /abs/b/camera.yaml\n"
             "  - name: c\n    source: c.avi\n");
  const auto manifest = monocle::read_manifest(dir / "sub/m.yaml");
  ASSERT_EQ(manifest.clips.size(), 3U);
  ASSERT_TRUE(manifest.clips[0].camera.has_value());
  EXPECT_EQ(*manifest.clips[0].camera, dir.path() / "scenarios/a/camera.yaml");
  ASSERT_TRUE(manifest.clips[1].camera.has_value());
  EXPECT_EQ(*manifest.clips[1].camera, "/abs/b/camera.yaml");
  EXPECT_FALSE(manifest.clips[2].camera.has_value());
}

TEST(EvalManifest, CameraThatIsNotAPathIsAnErrorWithItsPlace) {
  const TempDir dir;
  const auto file = (dir / "m.yaml").string();
  write_text(dir / "m.yaml",
             "clips:\n  - name: a\n    source: a.avi\n    camera: [x, y]\n"
             "  - name: b\n    source: b.avi\n    camera:\n      height_m: 0.8\n"
             "  - name: c\n    source: c.avi\n    camera: ''\n");
  const std::string text = error_of([&] { monocle::read_manifest(dir / "m.yaml"); });
  EXPECT_NE(text.find(file + ":4:13: error: 'camera' must be a non-empty text value"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(file + ":8:7: error: 'camera' must be a non-empty text value"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find(file + ":11:13: error: 'camera' must be a non-empty text value"),
            std::string::npos)
      << text;
}

// Found by fuzz_manifest (tests/fuzz/corpus/manifest/edge_map_key.yaml):
// a list or map as a key made yaml-cpp throw BadConversion, not InputError.
TEST(EvalManifest, AKeyThatIsAListOrAMapIsAnErrorWithItsPlace) {
  const std::string clip_key = error_of(
      [] { monocle::parse_manifest("clips:\n  - ? {name: a}\n    : source\n", "/m/m.yaml"); });
  EXPECT_NE(clip_key.find("/m/m.yaml:2:7: error: a key must be a name"), std::string::npos)
      << clip_key;
  const std::string top_key = error_of([] {
    monocle::parse_manifest("? [a, b]\n: 1\nclips:\n  - {name: a, source: a.avi}\n", "/m/m.yaml");
  });
  EXPECT_NE(top_key.find("/m/m.yaml:1:3: error: a key must be a name"), std::string::npos)
      << top_key;
  const std::string include_key = error_of(
      [] { monocle::parse_manifest("include:\n  - {manifest: o.yaml, [set]: x}\n", "/m/m.yaml"); });
  EXPECT_NE(include_key.find("/m/m.yaml:2:24: error: a key must be a name"), std::string::npos)
      << include_key;
}

TEST(EvalLabels, ReadsValuesInfinityAndEmptyFields) {
  const TempDir dir;
  write_text(dir / "labels.csv", "frame,obstacle,distance_m,ttc_s\n0,1,1.5,3.0\n2,,,inf\n1,0,,\n");
  const auto labels = monocle::read_labels(dir / "labels.csv");
  ASSERT_EQ(labels.size(), 3U);
  EXPECT_TRUE(*labels[0].obstacle);
  EXPECT_DOUBLE_EQ(*labels[0].distance_m, 1.5);
  EXPECT_FALSE(*labels[1].obstacle);
  EXPECT_FALSE(labels[1].ttc_s.has_value());
  EXPECT_FALSE(labels[2].obstacle.has_value());
  EXPECT_TRUE(std::isinf(*labels[2].ttc_s));
}

TEST(EvalLabels, BadRowsNameTheirLine) {
  const TempDir dir;
  const auto file = (dir / "labels.csv").string();
  write_text(dir / "labels.csv",
             "frame,obstacle,distance_m,ttc_s\n0,1,,\n0,1,,\n1,yes,,\n2,0,far,\n");
  const std::string text = error_of([&] { monocle::read_labels(dir / "labels.csv"); });
  EXPECT_NE(text.find(file + ":3: error: frame 0 is labelled twice"), std::string::npos) << text;
  EXPECT_NE(text.find(file + ":4: error: obstacle must be 1, 0 or empty"), std::string::npos)
      << text;
  EXPECT_NE(text.find(file + ":5: error: distance_m must be a number"), std::string::npos) << text;
  // "inf" alone means never / nothing ahead; NaN and -inf are no label.
  write_text(dir / "labels.csv",
             "frame,obstacle,distance_m,ttc_s\n0,1,-inf,\n1,1,,nan\n2,1,,-inf\n3,1,,inf\n");
  const std::string infinite = error_of([&] { monocle::read_labels(dir / "labels.csv"); });
  EXPECT_NE(infinite.find(file + ":2: error: distance_m must be a number"), std::string::npos)
      << infinite;
  EXPECT_NE(infinite.find(file + ":3: error: ttc_s must be a number"), std::string::npos)
      << infinite;
  EXPECT_NE(infinite.find(file + ":4: error: ttc_s must be a number"), std::string::npos)
      << infinite;
  EXPECT_EQ(infinite.find(file + ":5:"), std::string::npos) << infinite;
  write_text(dir / "labels.csv", "frame,obstacle\n");
  EXPECT_NE(
      error_of([&] { monocle::read_labels(dir / "labels.csv"); }).find(":1: error: header must be"),
      std::string::npos);
}

}  // namespace
