// Every input file is checked before a parser sees it: a regular file, no
// larger than its limit; YAML configuration is one document without aliases
// or deep nesting. Each refusal names the file, says why and exits 2.
#include "host_process.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/base/input_file.hpp"
#include "monocle/hardware/orientation_track.hpp"
#include "monocle/hardware/speed_track.hpp"
#include "monocle/ontology/ontology_parse.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <functional>
#include <string>

namespace {

using monocle::InputError;
using monocle::test::TempDir;

std::string error_of(const std::function<void()>& load) {
  try {
    load();
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

std::string ontology_error(const std::filesystem::path& file) {
  return error_of([&] { (void)monocle::load_ontology(file); });
}

TEST(BoundedInputs, NonRegularFilesAreRefusedWithoutReading) {
  const TempDir dir;
  ASSERT_EQ(mkfifo((dir / "fifo").c_str(), 0600), 0);  // opening it to read would block
  EXPECT_EQ(ontology_error("/dev/zero"),
            "/dev/zero: error: is not a regular file (a device, a FIFO or a socket); --config "
            "reads an ontology file from disk");
  EXPECT_NE(ontology_error(dir / "fifo").find("is not a regular file"), std::string::npos);
  EXPECT_NE(ontology_error(dir.path())
                .find("is a directory, not an ontology file; give --config "
                      "the file itself"),
            std::string::npos);
  const std::string imu = error_of([&] { (void)monocle::OrientationTrack::load(dir.path()); });
  EXPECT_NE(imu.find("is a directory, not an IMU file; give --imu the file itself"),
            std::string::npos)
      << imu;
  const std::string odometry = error_of([&] { (void)monocle::SpeedTrack::load("/dev/zero"); });
  EXPECT_NE(odometry.find("--odometry reads an odometry file from disk"), std::string::npos)
      << odometry;
}

TEST(BoundedInputs, FilesOverTheirLimitAreRefusedBeforeParsing) {
  const TempDir dir;
  // Sparse: the size is what is checked, nothing is written.
  monocle::test::write_text(dir / "big.yaml", "version: 1\n");
  std::filesystem::resize_file(dir / "big.yaml", monocle::kMaxConfigBytes + 1);
  EXPECT_NE(ontology_error(dir / "big.yaml")
                .find("more than the 1 MiB an ontology file may have; is it the right file?"),
            std::string::npos);
  monocle::test::write_text(dir / "imu.csv", "t,pitch_deg,roll_deg\n");
  std::filesystem::resize_file(dir / "imu.csv", monocle::kMaxSidecarBytes + 1);
  const std::string imu = error_of([&] { (void)monocle::OrientationTrack::load(dir / "imu.csv"); });
  EXPECT_NE(imu.find("more than the 64 MiB an IMU file may have"), std::string::npos) << imu;
}

TEST(BoundedInputs, OneYamlDocumentWithoutAliasesOrDeepNesting) {
  const TempDir dir;
  monocle::test::write_text(dir / "two.yaml",
                            "version: 1\nagents: {a: {}}\n---\nversion: 1\nagents: {b: {}}\n");
  EXPECT_EQ(ontology_error(dir / "two.yaml"),
            (dir / "two.yaml").string() +
                ":3:1: error: a second YAML document starts here; an ontology file is one "
                "document: remove the '---' and what follows, or merge it into the first");
  monocle::test::write_text(dir / "alias.yaml", "version: 1\nx: &w {weight: 2}\nagents: {a: *w}\n");
  EXPECT_NE(ontology_error(dir / "alias.yaml")
                .find(":3:13: error: YAML aliases (*name) are not "
                      "allowed in an ontology file"),
            std::string::npos);
  monocle::test::write_text(dir / "deep.yaml", "version: 1\nagents: " + std::string(10000, '[') +
                                                   std::string(10000, ']') + "\n");
  EXPECT_NE(ontology_error(dir / "deep.yaml").find("nesting deeper than 32 levels"),
            std::string::npos);
  monocle::test::write_text(dir / "camera.yaml", "camera: {height_m: 1, fx: 500}\n---\n");
  const std::string camera =
      error_of([&] { (void)monocle::load_camera_file(dir / "camera.yaml"); });
  EXPECT_NE(camera.find("a camera file is one document"), std::string::npos) << camera;
}

TEST(BoundedInputs, TheHostExitsTwoOnAnUnreadableConfig) {
  const monocle::test::HostRun run = monocle::test::run_host({"check", "--config", "/dev/zero"});
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find("/dev/zero: error: is not a regular file"), std::string::npos) << run.err;
}

}  // namespace
