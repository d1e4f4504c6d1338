// The confidence calibration file: its maps, reading and writing it, its
// errors, and the ontology key that references it.
#include "monocle/base/diagnostics.hpp"
#include "monocle/ontology/confidence_calibration.hpp"
#include "monocle/ontology/ontology_bind.hpp"
#include "monocle/ontology/ontology_parse.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using monocle::CalibrationMethod;
using monocle::ConfidenceMap;

// A folder of this test's own: ctest runs the tests of one file in parallel.
fs::path write_temp(const std::string& name, const std::string& text) {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path folder =
      fs::temp_directory_path() /
      ("monocle_test_calibration_" + std::string(test->name()) + "_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  fs::path file = folder / name;
  std::ofstream(file) << text;
  return file;
}

std::string load_errors(const std::string& text) {
  try {
    (void)monocle::load_confidence_calibration(write_temp("bad.yaml", text), "the test");
  } catch (const monocle::InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(ConfidenceMap, IsotonicInterpolatesBetweenKnotsAndIsFlatBeyond) {
  const ConfidenceMap map{CalibrationMethod::isotonic, {0.2, 0.6, 0.9}, {0.3, 0.5, 0.9}, 1, 0, 10};
  EXPECT_NEAR(map.probability(0.0), 0.3, 1e-12);
  EXPECT_NEAR(map.probability(0.4), 0.4, 1e-12);
  EXPECT_NEAR(map.probability(0.75), 0.7, 1e-12);
  EXPECT_NEAR(map.probability(1.0), 0.9, 1e-12);
}

TEST(ConfidenceMap, PlattIsALogisticCurveOfTheLogOdds) {
  const ConfidenceMap identity{};
  EXPECT_NEAR(identity.probability(0.7), 0.7, 1e-9);
  const ConfidenceMap halved{CalibrationMethod::platt, {}, {}, 0.5, 0.0, 10};
  EXPECT_NEAR(halved.probability(0.9), 1.0 / (1.0 + std::sqrt(1.0 / 9.0)), 1e-9);
}

TEST(ConfidenceMap, StaysAwayFromZeroAndOneAndSurvivesNan) {
  const ConfidenceMap sure{CalibrationMethod::isotonic, {0.0, 1.0}, {0.0, 1.0}, 1, 0, 10};
  EXPECT_DOUBLE_EQ(sure.probability(0.0), monocle::kLeastProbability);
  EXPECT_DOUBLE_EQ(sure.probability(1.0), 1.0 - monocle::kLeastProbability);
  EXPECT_DOUBLE_EQ(sure.probability(std::nan("")), 0.5);
}

TEST(CalibrationFile, WrittenTextReadsBackTheSame) {
  monocle::ConfidenceCalibration calibration;
  calibration.command = "monocle calibrate-confidence --manifest \"m.yaml\" --out c.yaml";
  calibration.fitted_on = {"clip-a", "clip b"};
  calibration.fused_bias = -0.25;
  monocle::AgentCalibration flow;
  flow.agent_id = "optical_flow";
  flow.version = "2.0.0";
  flow.fused_weight = 1.5;
  flow.obstacle_answer =
      ConfidenceMap{CalibrationMethod::isotonic, {0.1, 0.5}, {0.2, 0.7}, 1, 0, 40};
  flow.clear_answer = ConfidenceMap{CalibrationMethod::platt, {}, {}, 0.8, -0.1, 60};
  monocle::AgentCalibration floor;
  floor.agent_id = "floor_detection";
  floor.version = "3.1.0";
  floor.any_answer = ConfidenceMap{};
  calibration.agents = {flow, floor};

  const fs::path file =
      write_temp("round_trip.yaml", monocle::confidence_calibration_text(calibration));
  const monocle::ConfidenceCalibration read = monocle::load_confidence_calibration(file, "test");
  EXPECT_EQ(read.command, calibration.command);
  EXPECT_EQ(read.fitted_on, calibration.fitted_on);
  EXPECT_DOUBLE_EQ(read.fused_bias, -0.25);
  ASSERT_EQ(read.agents.size(), 2U);
  const monocle::AgentCalibration* got = read.find("optical_flow");
  ASSERT_NE(got, nullptr);
  EXPECT_EQ(got->version, "2.0.0");
  EXPECT_DOUBLE_EQ(got->fused_weight, 1.5);
  for (const double c : {0.0, 0.3, 0.6, 1.0}) {
    EXPECT_DOUBLE_EQ(got->probability_right(true, c), flow.probability_right(true, c));
    EXPECT_DOUBLE_EQ(got->probability_right(false, c), flow.probability_right(false, c));
  }
  EXPECT_EQ(got->obstacle_answer->samples, 40U);
  EXPECT_TRUE(read.find("floor_detection")->any_answer.has_value());
}

TEST(CalibrationFile, ProblemsAreNamedWithTheirLine) {
  const std::string errors = load_errors(
      "format: 1\n"
      "agents:\n"
      "  optical_flow:\n"
      "    version: 2.0.0\n"
      "    any: {method: spline}\n"
      "  floor_detection:\n"
      "    any:\n"
      "      method: isotonic\n"
      "      confidence: [0.1, 0.5]\n"
      "      probability: [0.6, 0.4]\n");
  EXPECT_NE(errors.find("bad.yaml:5:"), std::string::npos) << errors;
  EXPECT_NE(errors.find("isotonic, platt"), std::string::npos) << errors;
  EXPECT_NE(errors.find("bad.yaml:6:"), std::string::npos) << errors;  // no version
  EXPECT_NE(errors.find("needs 'version'"), std::string::npos) << errors;
  EXPECT_NE(errors.find("bad.yaml:10:"), std::string::npos) << errors;  // falling probabilities
  EXPECT_NE(errors.find("at least the one before"), std::string::npos) << errors;
}

TEST(CalibrationFile, NotACalibrationIsRefusedWithWhatToDo) {
  EXPECT_NE(load_errors("- a\n- b\n").find("monocle calibrate-confidence"), std::string::npos);
  EXPECT_NE(load_errors("agents: {}\n").find("missing required key 'format'"), std::string::npos);
  EXPECT_NE(load_errors("format: 2\nagents: {}\n").find("'format'"), std::string::npos);
}

TEST(OntologyArbiter, CalibratedAndFusedNeedACalibrationFile) {
  try {
    (void)monocle::parse_ontology("version: 1\nhost: {arbiter: fused}\nagents: {a: {}}\n",
                                  "o.yaml");
    FAIL() << "accepted a fused arbiter without calibration";
  } catch (const monocle::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("o.yaml:2:"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("calibrate-confidence"), std::string::npos);
  }
  const monocle::Ontology ontology = monocle::parse_ontology(
      "version: 1\nhost: {arbiter: calibrated, calibration: c.yaml}\nagents: {a: {}}\n",
      "/some/folder/o.yaml");
  EXPECT_EQ(ontology.host.arbiter, monocle::ArbiterKind::calibrated);
  EXPECT_EQ(ontology.host.calibration.value_or(""), fs::path("/some/folder/c.yaml"));
}

TEST(OntologyArbiter, AnEntryForAnotherPluginVersionIsDropped) {
  monocle::ConfidenceCalibration calibration;
  for (const char* id : {"fresh", "stale"}) {
    monocle::AgentCalibration agent;
    agent.agent_id = id;
    agent.version = "1.0.0";
    agent.any_answer = ConfidenceMap{};
    calibration.agents.push_back(agent);
  }
  const fs::path file =
      write_temp("versions.yaml", monocle::confidence_calibration_text(calibration));
  monocle::Ontology ontology = monocle::parse_ontology(
      "version: 1\nhost: {arbiter: calibrated, calibration: " + file.string() +
          "}\nagents: {fresh: {}, stale: {}}\n",
      "o.yaml");
  std::vector<monocle::AgentSchema> schemas(2);
  schemas[0].id = "fresh";
  schemas[0].version = "1.0.0";
  schemas[1].id = "stale";
  schemas[1].version = "1.1.0";
  monocle::bind_calibration(ontology, schemas, {"fresh", "stale"});
  ASSERT_TRUE(ontology.calibration.has_value());
  EXPECT_NE(ontology.calibration->find("fresh"), nullptr);
  EXPECT_EQ(ontology.calibration->find("stale"), nullptr);
}

TEST(OntologyArbiter, AMissingCalibrationFileNamesTheOntologyLine) {
  monocle::Ontology ontology = monocle::parse_ontology(
      "version: 1\nhost:\n  arbiter: fused\n  calibration: /nonexistent/c.yaml\nagents: {a: {}}\n",
      "o.yaml");
  try {
    monocle::bind_calibration(ontology, {}, {"a"});
    FAIL() << "accepted a missing calibration file";
  } catch (const monocle::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/c.yaml"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("o.yaml:4"), std::string::npos) << error.what();
  }
}

}  // namespace
