// The built plugin through the C ABI, as the host loads it: dlopen, the one
// exported entry point, the version negotiation, create() with every
// parameter at its default, a frame's two calls and destroy(). What the
// host then adds (loading checks, scheduling, decisions) is exercised by
// running it: README.md, "Run it beside the shipped agents".
#include "scenes.hpp"

#include <monocle/agent_abi.h>

#include <gtest/gtest.h>

#include <dlfcn.h>

#include <memory>
#include <string>
#include <vector>

namespace {{name}}::test {
namespace {

struct LibraryCloser {
  void operator()(void* library) const noexcept { dlclose(library); }
};
using Library = std::unique_ptr<void, LibraryCloser>;

// The host services, with log lines kept for the test to read.
struct Services {
  std::vector<std::string> lines;
  monocle_host table{};

  Services() {
    table.struct_size = sizeof(table);
    table.abi_version = MONOCLE_ABI_VERSION;
    table.host_data = this;
    table.log = [](const monocle_host* self, int32_t /*level*/, const char* message) {
      static_cast<Services*>(self->host_data)->lines.emplace_back(message);
    };
    table.post_message = [](const monocle_host*, const monocle_message*) -> monocle_status {
      return MONOCLE_OK;
    };
    table.now_ns = [](const monocle_host*) -> int64_t { return 0; };
    table.state_dir = [](const monocle_host*) -> const char* { return nullptr; };
  }
};

class PluginTest : public ::testing::Test {
 protected:
  void SetUp() override {
    library_.reset(dlopen(PLUGIN_FILE, RTLD_NOW | RTLD_LOCAL));
    ASSERT_NE(library_, nullptr) << dlerror();
    void* symbol = dlsym(library_.get(), "monocle_agent_entry_v1");
    ASSERT_NE(symbol, nullptr) << "the plugin does not export monocle_agent_entry_v1";
    const auto entry = reinterpret_cast<monocle_agent_entry_fn>(symbol);
    ASSERT_EQ(entry(1, MONOCLE_ABI_VERSION, &api_), MONOCLE_OK);
    ASSERT_NE(api_, nullptr);
  }

  Library library_;
  const monocle_agent_api* api_ = nullptr;
};

TEST_F(PluginTest, ExportsOnlyTheEntryPointsTable) {
  EXPECT_EQ(api_->abi_version, static_cast<uint32_t>(MONOCLE_ABI_VERSION));
  ASSERT_NE(api_->descriptor, nullptr);
  EXPECT_STREQ(api_->descriptor->id, "{{name}}");
  EXPECT_NE(api_->create, nullptr);
  EXPECT_NE(api_->destroy, nullptr);
  EXPECT_NE(api_->evaluate_confidence, nullptr);
  EXPECT_NE(api_->process, nullptr);
  EXPECT_NE(api_->last_error, nullptr);
}

TEST_F(PluginTest, RefusesAHostThatSpeaksOnlyANewerRevision) {
  const auto entry =
      reinterpret_cast<monocle_agent_entry_fn>(dlsym(library_.get(), "monocle_agent_entry_v1"));
  const monocle_agent_api* api = nullptr;
  EXPECT_EQ(entry(MONOCLE_ABI_VERSION + 1, MONOCLE_ABI_VERSION + 1, &api),
            MONOCLE_ERROR_ABI_MISMATCH);
  EXPECT_EQ(api, nullptr);
}

TEST_F(PluginTest, RunsAFrameThroughTheAbi) {
  Services services;
  const std::vector<monocle_param_value> values = default_values(*api_->descriptor);
  monocle_agent* raw = nullptr;
  ASSERT_EQ(
      api_->create(&services.table, values.data(), static_cast<uint32_t>(values.size()), &raw),
      MONOCLE_OK);
  const auto destroy = api_->destroy;
  const std::unique_ptr<monocle_agent, decltype(destroy)> agent(raw, destroy);

  const TestFrame scene(floor_scene(150, 200));
  float confidence = -1.0F;
  ASSERT_EQ(api_->evaluate_confidence(agent.get(), &scene.frame(), &confidence), MONOCLE_OK)
      << api_->last_error(agent.get());
  EXPECT_GE(confidence, 0.0F);
  EXPECT_LE(confidence, 1.0F);

  monocle_result result{};  // zero-filled with struct_size set, as the host does
  result.struct_size = sizeof(result);
  ASSERT_EQ(api_->process(agent.get(), &scene.frame(), &result), MONOCLE_OK)
      << api_->last_error(agent.get());
  EXPECT_EQ(result.obstacle, 1);
  EXPECT_GT(result.confidence, 0.5F);
  EXPECT_STREQ(api_->last_error(agent.get()), "");
}

}  // namespace
}  // namespace {{name}}::test
