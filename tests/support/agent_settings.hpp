// Agent settings for tests that create agents without an ontology file:
// every declared parameter at its default, some overridden by text.
// Header-only: only tests that link the host library include it.
#ifndef MONOCLE_TESTS_AGENT_SETTINGS_HPP
#define MONOCLE_TESTS_AGENT_SETTINGS_HPP

#include <monocle/agent/agent_instance.hpp>
#include <monocle/plugin/plugin_library.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <string>

namespace monocle::test {

using ParamOverrides = std::map<std::string, std::string>;

// A plugin the test suite built, from $MONOCLE_TEST_PLUGIN_DIR/<folder>/<file>.
inline std::shared_ptr<const PluginLibrary> load_test_plugin(const std::string& folder,
                                                             const std::string& file) {
  return PluginLibrary::load(std::filesystem::path(MONOCLE_TEST_PLUGIN_DIR) / folder / file);
}

inline AgentSettings settings_with_defaults(const AgentSchema& schema, const std::string& id,
                                            const ParamOverrides& overrides = {},
                                            int min_period = 1, int max_period = 10) {
  AgentSettings settings;
  settings.id = id;
  settings.min_period = min_period;
  settings.max_period = max_period;
  for (const ParamSpec& spec : schema.params) {
    ParamValue value{spec.key, spec.type, spec.default_number, spec.default_text, true};
    if (const auto it = overrides.find(spec.key); it != overrides.end()) {
      if (spec.type == MONOCLE_PARAM_CHOICE) {
        value.text = it->second;
      } else {
        value.number = std::stod(it->second);
      }
      value.defaulted = false;
    }
    settings.params.push_back(value);
  }
  return settings;
}

// One agent called `id` from `plugin` with defaults and `overrides`.
inline std::unique_ptr<AgentInstance> make_test_agent(
    const std::shared_ptr<const PluginLibrary>& plugin, MessageSpace& space, const std::string& id,
    const ParamOverrides& overrides = {}, int min_period = 1, int max_period = 10,
    int quarantine_after = 3) {
  return std::make_unique<AgentInstance>(
      plugin, settings_with_defaults(plugin->schema(), id, overrides, min_period, max_period),
      space, quarantine_after);
}

}  // namespace monocle::test

#endif
