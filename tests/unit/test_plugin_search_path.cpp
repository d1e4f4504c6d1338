// Where plugins are looked for: the given folders, MONOCLE_PLUGIN_PATH, the
// user's folder, the shipped folder, in that order; an agent id in two files
// is an error naming both unless the ontology pins one (agents.<id>.plugin).
#include "host_process.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/plugin/plugin_catalog.hpp"
#include "monocle/plugin/plugin_search_path.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;
using monocle::test::run_host;
using monocle::test::TempDir;
using monocle::test::write_text;

const fs::path kGood = fs::path(MONOCLE_TEST_PLUGIN_DIR) / "good";

// Sets an environment variable for one test, and puts it back.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;  // NOLINT(concurrency-mt-unsafe)
    ::setenv(name, value.c_str(), 1);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;
  ScopedEnv(ScopedEnv&&) = delete;
  ScopedEnv& operator=(ScopedEnv&&) = delete;
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(PluginSearchPath, GivenThenEnvironmentThenUserThenShipped) {
  const ScopedEnv path("MONOCLE_PLUGIN_PATH", "/opt/a::/opt/b");
  const ScopedEnv data("XDG_DATA_HOME", "/home/me/data");
  const std::vector<monocle::PluginFolder> folders =
      monocle::plugin_search_path({"/given/one", "/given/two"});
  ASSERT_EQ(folders.size(), 6U);
  EXPECT_EQ(folders[0].path, "/given/one");
  EXPECT_TRUE(folders[0].required);
  EXPECT_EQ(folders[1].path, "/given/two");
  EXPECT_EQ(folders[2].path, "/opt/a");
  EXPECT_FALSE(folders[2].required);
  EXPECT_EQ(folders[3].path, "/opt/b");
  EXPECT_EQ(folders[4].path, "/home/me/data/monocle/plugins");
  EXPECT_EQ(folders[5].path, monocle::default_plugin_folder());
}

TEST(PluginSearchPath, UserFolderDefaultsUnderHome) {
  const ScopedEnv data("XDG_DATA_HOME", "");
  const ScopedEnv home("HOME", "/home/me");
  EXPECT_EQ(monocle::user_plugin_folder(), "/home/me/.local/share/monocle/plugins");
}

TEST(PluginSearchPath, AbsentOptionalFoldersAreSkippedAndAGivenOneMustExist) {
  const monocle::PluginCatalog catalog = monocle::PluginCatalog::search(
      {{"/nonexistent/monocle", "MONOCLE_PLUGIN_PATH", false}, {kGood, "--plugin-path", true}});
  ASSERT_EQ(catalog.folders().size(), 1U);
  EXPECT_NE(catalog.find("test_good"), nullptr);
  EXPECT_THROW(
      (void)monocle::PluginCatalog::search({{"/nonexistent/monocle", "--plugin-path", true}}),
      monocle::InputError);
}

TEST(PluginSearchPath, AFolderReachedThroughALinkIsScannedOnce) {
  // config/../build/lib/monocle/plugins in an ontology, a linked checkout or
  // a user folder linked to the shipped one: the same files, not a second
  // provider of every agent.
  TempDir dir;
  fs::create_directory_symlink(kGood, dir / "linked");
  const monocle::PluginCatalog catalog = monocle::PluginCatalog::search(
      {{dir / "linked", "--plugin-path", true}, {kGood, "the shipped folder", false}},
      std::vector<std::string>{"test_good"});
  EXPECT_EQ(catalog.folders().size(), 1U);
  EXPECT_NE(catalog.find("test_good"), nullptr);
  EXPECT_TRUE(catalog.problems().empty());
}

TEST(PluginSearchPath, AnIdInTwoFoldersIsAnErrorNamingBothUnlessPinned) {
  TempDir dir;
  fs::create_directories(dir / "mine");
  fs::copy_file(kGood / "monocle_agent_test_good.so", dir / "mine" / "monocle_agent_test_good.so");
  const std::vector<monocle::PluginFolder> both{{dir / "mine", "--plugin-path", true},
                                                {kGood, "MONOCLE_PLUGIN_PATH", false}};
  try {
    (void)monocle::PluginCatalog::search(both, std::vector<std::string>{"test_good"});
    FAIL() << "accepted agent test_good from two files";
  } catch (const monocle::InputError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find((kGood / "monocle_agent_test_good.so").string()), std::string::npos)
        << text;
    EXPECT_NE(text.find((dir / "mine" / "monocle_agent_test_good.so").string()), std::string::npos)
        << text;
    EXPECT_NE(text.find("'plugin: FILE'"), std::string::npos) << text;
  }
  // Pinned, the named file provides it and the other is left alone.
  const monocle::PluginCatalog pinned =
      monocle::PluginCatalog::search(both, std::vector<std::string>{"test_good"},
                                     {{"test_good", kGood / "monocle_agent_test_good.so"}});
  ASSERT_NE(pinned.find("test_good"), nullptr);
  EXPECT_EQ(pinned.find("test_good")->file(), kGood / "monocle_agent_test_good.so");
  EXPECT_TRUE(pinned.problems().empty());
}

TEST(PluginSearchPath, AnAgentFoundThroughTheEnvironmentRunsBesideTheShippedOnes) {
  // Through the real binary: MONOCLE_PLUGIN_PATH adds the test agent; the
  // shipped optical_flow still comes from the shipped folder.
  const ScopedEnv path("MONOCLE_PLUGIN_PATH", kGood.string());
  TempDir dir;
  write_text(dir / "both.yaml",
             "version: 1\nagents:\n  optical_flow: {}\n  test_good: {params: {dark_below: 100}}\n");
  const auto run =
      run_host({"run", "--config", (dir / "both.yaml").string(), "--source",
                std::string(MONOCLE_SOURCE_DIR) + "/tests/data/sample/video.avi", "--max-frames",
                "3", "--out", (dir / "out.jsonl").string(), "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string out = monocle::test::read_text(dir / "out.jsonl");
  EXPECT_NE(out.find("\"test_good\":{"), std::string::npos);
  EXPECT_NE(out.find("\"optical_flow\":{"), std::string::npos);
}

TEST(PluginSearchPath, APinnedFileThatProvidesAnotherAgentIsAnError) {
  TempDir dir;
  write_text(dir / "o.yaml", "version: 1\nagents:\n  test_failing:\n    plugin: " +
                                 (kGood / "monocle_agent_test_good.so").string() + "\n");
  const auto run =
      run_host({"check", "--config", (dir / "o.yaml").string(), "--plugin-path", kGood.string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(
      run.err.find("pins agent 'test_failing' to this file, but it provides agent 'test_good'"),
      std::string::npos)
      << run.err;
}

}  // namespace
