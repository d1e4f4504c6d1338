// The example ontologies in config/examples/ (a ground robot, an indoor drone,
// a phone, a dash camera): each states its camera and danger rule and passes
// `monocle check` with the shipped plugins, through the real binary.
#include "host_process.hpp"

#include <monocle/ontology/ontology_parse.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace {

std::vector<std::filesystem::path> examples() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(MONOCLE_SOURCE_DIR) + "/config/examples")) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  return files;
}

TEST(ExampleOntologies, EachStatesItsCameraAndDangerAndPassesCheck) {
  const std::vector<std::filesystem::path> files = examples();
  ASSERT_GE(files.size(), 4U);
  for (const std::filesystem::path& file : files) {
    SCOPED_TRACE(file.string());
    const monocle::Ontology ontology = monocle::load_ontology(file);
    ASSERT_TRUE(ontology.camera.has_value());
    EXPECT_GT(ontology.camera->height_m, 0.0);
    EXPECT_TRUE(ontology.camera->hfov_deg.has_value() || ontology.camera->fx.has_value());
    EXPECT_GT(ontology.danger.distance_m, 0.0);
    const monocle::test::HostRun run = monocle::test::run_host(
        {"check", "--config", file.string(), "--plugin-path", MONOCLE_PLUGIN_DIR});
    EXPECT_EQ(run.exit_code, 0) << run.err;
  }
}

}  // namespace
