// The optical_flow agent's declared parameters and its plugin entry point.
#include "flow_harness.hpp"

#include <gtest/gtest.h>

#include <dlfcn.h>

#include <filesystem>
#include <set>
#include <string>

namespace monocle::test {
namespace {

namespace flow = agents::optical_flow;

TEST(OpticalFlowDescriptor, DeclaresEveryParameterWithHelpAndValidDefault) {
  const monocle_agent_descriptor& descriptor = flow::optical_flow_descriptor();
  EXPECT_STREQ(descriptor.id, "optical_flow");
  ASSERT_GT(descriptor.param_count, 10U);
  std::set<std::string> keys;
  for (uint32_t i = 0; i < descriptor.param_count; ++i) {
    const monocle_param_decl& decl = descriptor.params[i];
    SCOPED_TRACE(decl.key);
    EXPECT_TRUE(keys.insert(decl.key).second) << "duplicate key";
    ASSERT_NE(decl.help, nullptr);
    EXPECT_GT(std::string(decl.help).size(), 10U);
    if (decl.type == MONOCLE_PARAM_CHOICE) {
      bool default_listed = false;
      for (const char* const* choice = decl.choices; *choice != nullptr; ++choice) {
        default_listed = default_listed || std::string(*choice) == decl.default_text;
      }
      EXPECT_TRUE(default_listed);
    } else {
      EXPECT_NE(decl.unit, nullptr);
      EXPECT_GE(decl.default_number, decl.min);
      EXPECT_LE(decl.default_number, decl.max);
    }
  }
  for (const char* required : {"ttc_method", "max_regions", "min_region_points",
                               "obstacle_vector_share", "max_corners", "fast_threshold"}) {
    EXPECT_EQ(keys.count(required), 1U) << required;
  }
  // The danger rule is the frame's (the ontology's `danger` section), not the agent's.
  EXPECT_EQ(keys.count("ttc_threshold_s"), 0U);
}

TEST(OpticalFlowDescriptor, TtcMethodOffersPerObjectByDefaultTheWholeFrameFitAndThePapersMethod) {
  const monocle_agent_descriptor& descriptor = flow::optical_flow_descriptor();
  const monocle_param_decl* method = nullptr;
  for (uint32_t i = 0; i < descriptor.param_count; ++i) {
    if (std::string(descriptor.params[i].key) == "ttc_method") method = &descriptor.params[i];
  }
  ASSERT_NE(method, nullptr);
  EXPECT_EQ(method->type, MONOCLE_PARAM_CHOICE);
  EXPECT_STREQ(method->default_text, "per_object");
  std::set<std::string> choices;
  for (const char* const* choice = method->choices; *choice != nullptr; ++choice) {
    choices.insert(*choice);
  }
  EXPECT_EQ(choices, (std::set<std::string>{"per_object", "robust_fit", "per_vector_centre"}));
}

TEST(OpticalFlowDescriptor, RejectsInconsistentSettings) {
  const sdk::Host host(nullptr);
  const FlowParams inverted({{"confidence_floor", 0.9}, {"confidence_ceiling", 0.2}});
  EXPECT_THROW(flow::OpticalFlowAgent(host, inverted.params()), std::invalid_argument);
  const FlowParams unknown({}, {{"ttc_method", "guess"}});
  EXPECT_THROW(flow::OpticalFlowAgent(host, unknown.params()), std::invalid_argument);
}

TEST(OpticalFlowDescriptor, ProcessRejectsAFrameWithoutGrayPlane) {
  const sdk::Host host(nullptr);
  const FlowParams defaults;
  flow::OpticalFlowAgent agent(host, defaults.params());
  monocle_frame frame{};
  frame.struct_size = sizeof(frame);
  monocle_result raw{};
  sdk::Result result(raw);
  EXPECT_THROW(agent.process(frame, result), std::runtime_error);
}

TEST(OpticalFlowDescriptor, PluginExportsTheEntryPointWithThisDescriptor) {
  const std::filesystem::path plugin =
      std::filesystem::path(MONOCLE_PLUGIN_DIR) / "monocle_agent_optical_flow.so";
  if (!std::filesystem::exists(plugin)) GTEST_SKIP() << "plugin not built: " << plugin;
  void* library = dlopen(plugin.c_str(), RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(library, nullptr) << dlerror();
  const auto entry =
      reinterpret_cast<monocle_agent_entry_fn>(dlsym(library, MONOCLE_AGENT_ENTRY_SYMBOL));
  ASSERT_NE(entry, nullptr);
  const monocle_agent_api* api = nullptr;
  ASSERT_EQ(entry(1, MONOCLE_ABI_VERSION, &api), MONOCLE_OK);
  ASSERT_NE(api, nullptr);
  EXPECT_STREQ(api->descriptor->id, "optical_flow");
  EXPECT_EQ(api->descriptor->param_count, flow::optical_flow_descriptor().param_count);
  // Plugins stay resident (never dlclose during a run); the test follows suit.
}

}  // namespace
}  // namespace monocle::test
