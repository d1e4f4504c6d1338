// isolation: process needs monocle-agent-runner beside the host: without it
// `monocle check` and `monocle run` stop before the first frame with the
// agent's file:line:column and what to do (exit 2), instead of failing at
// the first agent they create.
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

using monocle::test::read_text;
using monocle::test::TempDir;
using monocle::test::write_text;

TEST(IsolationSetup, AMissingRunnerIsBadInputNamingTheAgentsLine) {
  const TempDir dir;
  // The host alone in a folder of its own: no runner beside it.
  std::filesystem::create_directory(dir / "bin");
  std::filesystem::copy_file(MONOCLE_HOST_BINARY, dir / "bin" / "monocle");
  write_text(dir / "ontology.yaml",
             "version: 1\nagents:\n  test_good: {}\n  test_failing:\n    isolation: process\n");
  const std::string command = (dir / "bin" / "monocle").string() + " check --config " +
                              (dir / "ontology.yaml").string() + " --plugin-path " +
                              MONOCLE_TEST_PLUGIN_DIR + "/good > " + (dir / "out").string() +
                              " 2> " + (dir / "err").string();
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string err = read_text(dir / "err");
  EXPECT_NE(err.find((dir / "ontology.yaml").string() +
                     ":4:3: error: agent 'test_failing' has isolation: process, which needs " +
                     (dir / "bin" / "monocle-agent-runner").string() + "; it is missing"),
            std::string::npos)
      << err;
  EXPECT_EQ(err.find("test_good"), std::string::npos) << "only the isolated agent needs it";
}

TEST(IsolationSetup, WithTheRunnerBesideItTheSameFileChecksClean) {
  const TempDir dir;
  write_text(dir / "ontology.yaml",
             "version: 1\nagents:\n  test_good: {}\n  test_failing:\n    isolation: process\n");
  const auto run =
      monocle::test::run_host({"check", "--config", (dir / "ontology.yaml").string(),
                               "--plugin-path", std::string(MONOCLE_TEST_PLUGIN_DIR) + "/good"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
}

}  // namespace
