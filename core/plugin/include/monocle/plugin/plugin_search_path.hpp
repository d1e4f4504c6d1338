// Where agent plugins are looked for, in one order (the GStreamer way):
//   1. the folders given: every --plugin-path, in order (or, when none is
//      given, the ontology's host.plugin_path);
//   2. MONOCLE_PLUGIN_PATH, a colon-separated list of folders;
//   3. the user's folder: $XDG_DATA_HOME/monocle/plugins (default
//      ~/.local/share/monocle/plugins);
//   4. the shipped folder next to the executable (default_plugin_folder()).
// A given folder must exist; the others are skipped when absent. An agent id
// found in two files is an error naming both, unless the ontology pins the
// file (agents.<id>.plugin).
#ifndef MONOCLE_PLUGIN_PLUGIN_SEARCH_PATH_HPP
#define MONOCLE_PLUGIN_PLUGIN_SEARCH_PATH_HPP

#include <filesystem>
#include <string>
#include <vector>

namespace monocle {

struct PluginFolder {
  std::filesystem::path path;
  std::string origin;     // "--plugin-path", "MONOCLE_PLUGIN_PATH", "the user folder", ...
  bool required = false;  // missing = an error (it was given), else skipped
};

// [any thread] Reads the environment at each call.
std::vector<PluginFolder> plugin_search_path(const std::vector<std::filesystem::path>& given,
                                             const std::string& given_origin = "--plugin-path");

// The user's plugin folder, $XDG_DATA_HOME/monocle/plugins or
// ~/.local/share/monocle/plugins; empty when neither variable is set.
std::filesystem::path user_plugin_folder();

}  // namespace monocle

#endif
