// ABI negotiation and discovery through the real loader, on plugins the test
// suite builds: a good one and one for each way a plugin can be wrong.
#include <monocle/agent/agent_instance.hpp>
#include <monocle/base/diagnostics.hpp>
#include <monocle/plugin/plugin_catalog.hpp>

#include "agent_settings.hpp"
#include "test_frame.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <cmath>
#include <string>

namespace {

std::filesystem::path case_dir(const std::string& name) {
  return std::filesystem::path(MONOCLE_TEST_PLUGIN_DIR) / name;
}

std::string only_problem(const monocle::PluginCatalog& catalog) {
  EXPECT_EQ(catalog.problems().size(), 1U);
  return catalog.problems().empty() ? std::string() : catalog.problems().front().reason;
}

TEST(PluginLoading, GoodPluginNegotiatesAndDescribesItself) {
  const auto plugin = monocle::PluginLibrary::load(case_dir("good") / "monocle_agent_test_good.so");
  const monocle::AgentSchema& schema = plugin->schema();
  EXPECT_EQ(schema.id, "test_good");
  EXPECT_EQ(schema.version, "1.0.0");
  EXPECT_EQ(schema.abi_version, MONOCLE_ABI_VERSION);
  ASSERT_EQ(schema.params.size(), 5U);
  EXPECT_EQ(schema.params[0].key, "dark_below");
  EXPECT_EQ(schema.params[0].type, MONOCLE_PARAM_DOUBLE);
  EXPECT_DOUBLE_EQ(schema.params[0].default_number, 100.0);
  EXPECT_DOUBLE_EQ(schema.params[0].max, 255.0);
  EXPECT_EQ(schema.params[2].type, MONOCLE_PARAM_CHOICE);
  EXPECT_EQ(schema.params[2].choices,
            (std::vector<std::string>{"constant", "alternating", "ramp"}));
  EXPECT_TRUE(schema.library.is_absolute());
}

TEST(PluginLoading, FrozenRevisionOnePluginLoadsAndRunsAFrame) {
  // Built against tests/abi/v1/include, the revision-1 headers as published.
  const auto plugin = monocle::test::load_test_plugin("frozen_v1", "monocle_agent_frozen_v1.so");
  EXPECT_EQ(plugin->schema().id, "frozen_v1");
  EXPECT_EQ(plugin->schema().abi_version, 1U);
  ASSERT_EQ(plugin->schema().params.size(), 3U);
  EXPECT_EQ(plugin->schema().params[1].key, "ttc_s");
  monocle::MessageSpace space;
  const auto agent = monocle::test::make_test_agent(plugin, space, "frozen_v1");
  const monocle::test::TestFrame frame(cv::Mat(40, 80, CV_8UC1, cv::Scalar(30)), 4, 0.4);
  float confidence = 0.0F;
  ASSERT_TRUE(agent->evaluate_confidence(frame.frame(), confidence).ok);
  EXPECT_FLOAT_EQ(confidence, 0.6F);
  monocle_result result{};
  const monocle::CallOutcome outcome = agent->process(frame.frame(), result);
  ASSERT_TRUE(outcome.ok) << outcome.error;
  EXPECT_EQ(result.obstacle, 1);  // mean 30 < dark_below 100
  EXPECT_FLOAT_EQ(result.confidence, 0.75F);
  EXPECT_EQ(result.has_ttc, 1);
  EXPECT_DOUBLE_EQ(result.ttc_s, 2.5);
  EXPECT_EQ(result.has_region, 1);
  EXPECT_EQ(result.region.x, 20);
  EXPECT_EQ(result.region.width, 40);
  ASSERT_EQ(result.value_count, 2U);
  EXPECT_STREQ(result.values[0].name, "mean_gray");
  EXPECT_DOUBLE_EQ(result.values[0].value, 30.0);
  const auto messages = space.drain();
  ASSERT_EQ(messages.size(), 1U);
  EXPECT_EQ(messages[0].sender, "frozen_v1");
  EXPECT_EQ(messages[0].concept_name, "mean_gray");
  EXPECT_EQ(messages[0].frame, 4U);
}

TEST(PluginLoading, ScanFindsEveryGoodPluginInNameOrder) {
  const auto catalog = monocle::PluginCatalog::scan(case_dir("good"));
  ASSERT_EQ(catalog.plugins().size(), 2U);
  EXPECT_EQ(catalog.plugins()[0]->schema().id, "test_failing");
  EXPECT_EQ(catalog.plugins()[1]->schema().id, "test_good");
  EXPECT_TRUE(catalog.problems().empty());
  EXPECT_NE(catalog.find("test_good"), nullptr);
  EXPECT_EQ(catalog.find("nope"), nullptr);
}

TEST(PluginLoading, ScanSkipsConventionallyNamedPluginsThatAreNotWanted) {
  const auto catalog =
      monocle::PluginCatalog::scan(case_dir("good"), std::vector<std::string>{"test_good"});
  ASSERT_EQ(catalog.plugins().size(), 1U);
  EXPECT_EQ(catalog.plugins()[0]->schema().id, "test_good");
}

TEST(PluginLoading, PluginRefusingTheHostRangeIsAnAbiMismatch) {
  try {
    (void)monocle::PluginLibrary::load(case_dir("abi") / "monocle_agent_refuses_abi.so");
    FAIL() << "loaded a plugin that refused the ABI";
  } catch (const monocle::PluginLoadError& error) {
    EXPECT_EQ(error.failure(), monocle::PluginLoadFailure::abi_mismatch);
    EXPECT_NE(std::string(error.what()).find("monocle_agent_refuses_abi.so"), std::string::npos);
    EXPECT_NE(error.detail().find("rebuild the plugin"), std::string::npos);
  }
}

TEST(PluginLoading, PluginAnsweringOutsideTheRangeIsAnAbiMismatch) {
  try {
    (void)monocle::PluginLibrary::load(case_dir("abi") / "monocle_agent_answers_abi_99.so");
    FAIL() << "loaded a plugin that answered ABI 99";
  } catch (const monocle::PluginLoadError& error) {
    EXPECT_EQ(error.failure(), monocle::PluginLoadFailure::abi_mismatch);
    EXPECT_NE(error.detail().find("answered ABI 99"), std::string::npos);
  }
}

TEST(PluginLoading, LibraryWithoutEntryPointIsNotAPlugin) {
  const auto catalog = monocle::PluginCatalog::scan(case_dir("no_entry"));
  EXPECT_TRUE(catalog.plugins().empty());
  const std::string reason = only_problem(catalog);
  EXPECT_NE(reason.find("is not a monocle agent plugin"), std::string::npos) << reason;
  EXPECT_NE(reason.find("monocle_agent_entry_v1"), std::string::npos) << reason;
}

TEST(PluginLoading, MissingFunctionsAreNamed) {
  const auto catalog = monocle::PluginCatalog::scan(case_dir("missing_functions"));
  const std::string reason = only_problem(catalog);
  EXPECT_NE(reason.find("lacks required functions"), std::string::npos) << reason;
  EXPECT_NE(reason.find("process, last_error"), std::string::npos) << reason;
}

TEST(PluginLoading, DuplicateAgentIdKeepsTheFirstAndNamesBothFiles) {
  const auto catalog = monocle::PluginCatalog::scan(case_dir("duplicate"));
  ASSERT_EQ(catalog.plugins().size(), 1U);
  EXPECT_EQ(catalog.plugins()[0]->file().filename(), "duplicate_first.so");
  const std::string reason = only_problem(catalog);
  EXPECT_NE(reason.find("'test_good'"), std::string::npos) << reason;
  EXPECT_NE(reason.find("duplicate_first.so"), std::string::npos) << reason;
  EXPECT_EQ(catalog.problems()[0].file.filename(), "duplicate_second.so");
}

TEST(PluginLoading, UndefinedSymbolIsReportedAtLoadWithItsName) {
  const auto catalog = monocle::PluginCatalog::scan(case_dir("undefined"));
  const std::string reason = only_problem(catalog);
  EXPECT_NE(reason.find("has undefined symbols"), std::string::npos) << reason;
  EXPECT_NE(reason.find("monocle_symbol_that_does_not_exist"), std::string::npos) << reason;
}

TEST(PluginLoading, FileThatIsNotASharedObjectCannotBeLoaded) {
  const auto catalog = monocle::PluginCatalog::scan(case_dir("garbage"));
  const std::string reason = only_problem(catalog);
  EXPECT_NE(reason.find("cannot be loaded"), std::string::npos) << reason;
}

TEST(PluginLoading, MissingFolderIsAnInputError) {
  try {
    (void)monocle::PluginCatalog::scan(case_dir("no_such_folder"));
    FAIL();
  } catch (const monocle::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("no_such_folder"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("--plugin-path"), std::string::npos);
  }
}

TEST(PluginLoading, RealAgentPluginsExportOnlyTheEntryPoint) {
  // The in-tree agents are built with the SDK's CMake function; whatever is
  // in the real plugin folder must load cleanly.
  const std::filesystem::path folder(MONOCLE_PLUGIN_DIR);
  if (!std::filesystem::is_directory(folder)) GTEST_SKIP() << "no plugins built";
  const auto catalog = monocle::PluginCatalog::scan(folder);
  EXPECT_TRUE(catalog.problems().empty());
  EXPECT_FALSE(catalog.plugins().empty());
}

}  // namespace
