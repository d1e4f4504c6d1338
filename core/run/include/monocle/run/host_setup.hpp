// Everything that happens before the first frame: read the ontology, find
// the plugins, validate the one against the other. Shared by `monocle run`
// and `monocle check`, so check validates exactly what run would use.
#ifndef MONOCLE_RUN_HOST_SETUP_HPP
#define MONOCLE_RUN_HOST_SETUP_HPP

#include "monocle/ontology/ontology.hpp"
#include "monocle/plugin/plugin_catalog.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

struct HostSetupOptions {
  std::filesystem::path config;
  // Every --plugin-path, searched first, in order (then the ontology's
  // host.plugin_path only when there is none; then MONOCLE_PLUGIN_PATH, the
  // user's folder and the shipped one: plugin_search_path.hpp).
  std::vector<std::filesystem::path> plugin_paths;
  std::optional<std::string> only;           // --only ID: that agent alone
  bool log_level_from_command_line = false;  // else host.log_level applies
};

struct PreparedHost {
  Ontology ontology;
  PluginCatalog catalog;
  std::vector<std::string> active_ids;  // agents to create, in ontology order
};

// Throws InputError listing every problem (config errors with file:line:col,
// plugins that are missing or broken).
PreparedHost prepare_host(const HostSetupOptions& options);

}  // namespace monocle

#endif
