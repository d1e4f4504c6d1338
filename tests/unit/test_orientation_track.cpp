// OrientationTrack: interpolation, clamping, and every malformed-CSV case
// reported with its file:line and a hint.
#include "monocle/base/diagnostics.hpp"
#include "monocle/hardware/orientation_track.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace monocle {
namespace {

class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "monocle-imu-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  TempDir(TempDir&&) = delete;
  TempDir& operator=(TempDir&&) = delete;
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

std::filesystem::path write_file(const TempDir& dir, const std::string& content) {
  std::filesystem::path file = dir.path() / "imu.csv";
  std::ofstream(file, std::ios::binary) << content;
  return file;
}

OrientationTrack three_samples() {
  return OrientationTrack({{0.0, {-10.0F, 0.0F}}, {1.0, {-30.0F, 4.0F}}, {3.0, {-30.0F, -4.0F}}});
}

// Loads `content` expecting failure; returns the diagnostics.
Diagnostics load_errors(const std::string& content) {
  const TempDir dir;
  const std::filesystem::path file = write_file(dir, content);
  try {
    (void)OrientationTrack::load(file);
  } catch (const InputError& error) {
    for (const Diagnostic& d : error.diagnostics()) EXPECT_EQ(d.file, file);
    return error.diagnostics();
  }
  ADD_FAILURE() << "no error for:\n" << content;
  return {};
}

TEST(OrientationTrack, ExactAtSamples) {
  const OrientationTrack track = three_samples();
  EXPECT_FLOAT_EQ(track.at(0.0).pitch_deg, -10.0F);
  EXPECT_FLOAT_EQ(track.at(1.0).pitch_deg, -30.0F);
  EXPECT_FLOAT_EQ(track.at(1.0).roll_deg, 4.0F);
  EXPECT_FLOAT_EQ(track.at(3.0).roll_deg, -4.0F);
}

TEST(OrientationTrack, LinearBetweenSamples) {
  const OrientationTrack track = three_samples();
  EXPECT_FLOAT_EQ(track.at(0.5).pitch_deg, -20.0F);
  EXPECT_FLOAT_EQ(track.at(0.25).roll_deg, 1.0F);
  EXPECT_FLOAT_EQ(track.at(2.0).roll_deg, 0.0F);
  EXPECT_FLOAT_EQ(track.at(2.5).roll_deg, -2.0F);
}

TEST(OrientationTrack, ClampedOutsideTheRecording) {
  const OrientationTrack track = three_samples();
  EXPECT_FLOAT_EQ(track.at(-5.0).pitch_deg, -10.0F);
  EXPECT_FLOAT_EQ(track.at(100.0).roll_deg, -4.0F);
  EXPECT_FLOAT_EQ(track.at(std::numeric_limits<double>::quiet_NaN()).pitch_deg, -10.0F);
}

TEST(OrientationTrack, RepeatedTimestampIsAStep) {
  const OrientationTrack track(
      {{0.0, {0.0F, 0.0F}}, {1.0, {-10.0F, 0.0F}}, {1.0, {-50.0F, 0.0F}}, {2.0, {-50.0F, 0.0F}}});
  EXPECT_FLOAT_EQ(track.at(0.5).pitch_deg, -5.0F);
  EXPECT_FLOAT_EQ(track.at(1.0).pitch_deg, -50.0F);
  EXPECT_FLOAT_EQ(track.at(1.5).pitch_deg, -50.0F);
}

TEST(OrientationTrack, SingleSampleEverywhere) {
  const OrientationTrack track(std::vector<OrientationTrack::Sample>{{0.2, {-45.0F, 3.0F}}});
  EXPECT_FLOAT_EQ(track.at(0.0).pitch_deg, -45.0F);
  EXPECT_FLOAT_EQ(track.at(9.0).roll_deg, 3.0F);
}

TEST(OrientationTrack, ConstructorRejectsEmptyAndUnsorted) {
  EXPECT_THROW(OrientationTrack(std::vector<OrientationTrack::Sample>{}), std::invalid_argument);
  EXPECT_THROW(OrientationTrack(std::vector<OrientationTrack::Sample>{{1.0, {}}, {0.5, {}}}),
               std::invalid_argument);
}

TEST(OrientationTrack, LoadsWellFormedFile) {
  const TempDir dir;
  const auto file = write_file(dir, "t,pitch_deg,roll_deg\n0,-45,0\n0.5,-35.5,2\n1.0,-25,-2\n");
  const OrientationTrack track = OrientationTrack::load(file);
  ASSERT_EQ(track.samples().size(), 3U);
  EXPECT_DOUBLE_EQ(track.samples()[1].t, 0.5);
  EXPECT_FLOAT_EQ(track.samples()[1].orientation.pitch_deg, -35.5F);
  EXPECT_FLOAT_EQ(track.at(0.25).pitch_deg, -40.25F);
  EXPECT_FLOAT_EQ(track.at(0.75).roll_deg, 0.0F);
}

TEST(OrientationTrack, ToleratesWhitespaceCrlfBomAndBlankLines) {
  const TempDir dir;
  const auto file = write_file(
      dir, "\xEF\xBB\xBF  t , pitch_deg ,roll_deg \r\n 0 , -45 , 1 \r\n\r\n1,-15,3\r\n\r\n");
  const OrientationTrack track = OrientationTrack::load(file);
  ASSERT_EQ(track.samples().size(), 2U);
  EXPECT_FLOAT_EQ(track.at(0.5).pitch_deg, -30.0F);
  EXPECT_FLOAT_EQ(track.at(0.5).roll_deg, 2.0F);
}

TEST(OrientationTrack, MissingFileNamesItAndTheOption) {
  const std::filesystem::path missing = "/nonexistent/monocle/imu.csv";
  try {
    (void)OrientationTrack::load(missing);
    FAIL() << "no error";
  } catch (const InputError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find(missing.string()), std::string::npos) << text;
    EXPECT_NE(text.find("not found"), std::string::npos) << text;
    EXPECT_NE(text.find("--imu"), std::string::npos) << text;
  }
}

TEST(OrientationTrack, EmptyFile) {
  const Diagnostics errors = load_errors("");
  ASSERT_EQ(errors.size(), 1U);
  EXPECT_NE(errors[0].message.find("empty"), std::string::npos) << errors[0].to_string();
}

TEST(OrientationTrack, HeaderOnly) {
  const Diagnostics errors = load_errors("t,pitch_deg,roll_deg\n\n");
  ASSERT_EQ(errors.size(), 1U);
  EXPECT_NE(errors[0].message.find("no samples"), std::string::npos) << errors[0].to_string();
}

TEST(OrientationTrack, WrongHeader) {
  const Diagnostics errors = load_errors("time,pitch,roll\n0,-45,0\n");
  ASSERT_EQ(errors.size(), 1U);
  EXPECT_EQ(errors[0].mark.line, 1);
  EXPECT_NE(errors[0].message.find("t,pitch_deg,roll_deg"), std::string::npos);
  EXPECT_NE(errors[0].message.find("time,pitch,roll"), std::string::npos);
}

TEST(OrientationTrack, MissingHeaderIsReportedOnLineOne) {
  const Diagnostics errors = load_errors("0,-45,0\n1,-45,0\n");
  ASSERT_EQ(errors.size(), 1U);
  EXPECT_EQ(errors[0].mark.line, 1);
}

TEST(OrientationTrack, NonNumericValueNamesLineColumnAndField) {
  const Diagnostics errors = load_errors("t,pitch_deg,roll_deg\n0,-45,0\n0.1,abc,0\n");
  ASSERT_EQ(errors.size(), 1U);
  EXPECT_EQ(errors[0].mark.line, 3);
  EXPECT_EQ(errors[0].mark.column, 5);
  EXPECT_NE(errors[0].message.find("pitch_deg"), std::string::npos);
  EXPECT_NE(errors[0].message.find("abc"), std::string::npos);
  EXPECT_NE(errors[0].to_string().find("imu.csv:3:5: error:"), std::string::npos)
      << errors[0].to_string();
}

TEST(OrientationTrack, TrailingGarbageAndNonFiniteAreNotNumbers) {
  const Diagnostics errors =
      load_errors("t,pitch_deg,roll_deg\n0.1s,-45,0\n0.2,nan,0\n0.3,-45,inf\n0.4,-45,\n");
  ASSERT_EQ(errors.size(), 4U);
  EXPECT_EQ(errors[0].mark.line, 2);
  EXPECT_NE(errors[0].message.find("t is '0.1s'"), std::string::npos) << errors[0].message;
  EXPECT_EQ(errors[1].mark.line, 3);
  EXPECT_EQ(errors[2].mark.line, 4);
  EXPECT_EQ(errors[3].mark.line, 5);
  EXPECT_NE(errors[3].message.find("roll_deg"), std::string::npos) << errors[3].message;
}

TEST(OrientationTrack, WrongNumberOfValues) {
  const Diagnostics errors = load_errors("t,pitch_deg,roll_deg\n0,-45\n1,-45,0,7\n");
  ASSERT_EQ(errors.size(), 2U);
  EXPECT_EQ(errors[0].mark.line, 2);
  EXPECT_NE(errors[0].message.find("found 2"), std::string::npos) << errors[0].message;
  EXPECT_EQ(errors[1].mark.line, 3);
  EXPECT_NE(errors[1].message.find("found 4"), std::string::npos) << errors[1].message;
}

TEST(OrientationTrack, TimeGoingBackwardsNamesBothLines) {
  const Diagnostics errors = load_errors("t,pitch_deg,roll_deg\n0,-45,0\n0.5,-45,0\n0.4,-45,0\n");
  ASSERT_EQ(errors.size(), 1U);
  EXPECT_EQ(errors[0].mark.line, 4);
  EXPECT_NE(errors[0].message.find("backwards"), std::string::npos);
  EXPECT_NE(errors[0].message.find("line 3"), std::string::npos) << errors[0].message;
  EXPECT_NE(errors[0].message.find("sorted"), std::string::npos);
}

TEST(OrientationTrack, EqualTimesAreAllowed) {
  const TempDir dir;
  const auto file = write_file(dir, "t,pitch_deg,roll_deg\n0,-45,0\n0,-40,0\n1,-40,0\n");
  EXPECT_EQ(OrientationTrack::load(file).samples().size(), 3U);
}

TEST(OrientationTrack, AnglesOutOfRangeHintAtUnits) {
  const Diagnostics errors = load_errors("t,pitch_deg,roll_deg\n0,-95,0\n1,-45,200\n");
  ASSERT_EQ(errors.size(), 2U);
  EXPECT_EQ(errors[0].mark.line, 2);
  EXPECT_NE(errors[0].message.find("-90..90"), std::string::npos) << errors[0].message;
  EXPECT_EQ(errors[1].mark.line, 3);
  EXPECT_NE(errors[1].message.find("degrees"), std::string::npos) << errors[1].message;
}

TEST(OrientationTrack, ReportsEveryProblemAtOnce) {
  const Diagnostics errors = load_errors("t,pitch,roll_deg\nx,-45,0\n1,-45\n");
  ASSERT_EQ(errors.size(), 3U);
  EXPECT_EQ(errors[0].mark.line, 1);
  EXPECT_EQ(errors[1].mark.line, 2);
  EXPECT_EQ(errors[2].mark.line, 3);
}

TEST(OrientationTrack, RealSidecarFromSharedData) {
  const std::filesystem::path file =
      std::filesystem::path(MONOCLE_SHARED_DATA_DIR) / "visp_cube_floor" / "imu.csv";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " not present";
  const OrientationTrack track = OrientationTrack::load(file);
  EXPECT_GE(track.samples().size(), 2U);
  EXPECT_FLOAT_EQ(track.at(0.0).pitch_deg, -45.0F);
}

}  // namespace
}  // namespace monocle
