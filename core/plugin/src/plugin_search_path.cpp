#include "monocle/plugin/plugin_search_path.hpp"
#include "monocle/plugin/plugin_catalog.hpp"

#include <cstdlib>
#include <string_view>

namespace monocle {

std::filesystem::path user_plugin_folder() {
  const char* data_home = std::getenv("XDG_DATA_HOME");  // NOLINT(concurrency-mt-unsafe): read-only
  if (data_home != nullptr && *data_home != '\0') {
    return std::filesystem::path(data_home) / "monocle" / "plugins";
  }
  const char* home = std::getenv("HOME");  // NOLINT(concurrency-mt-unsafe): read-only
  if (home != nullptr && *home != '\0') {
    return std::filesystem::path(home) / ".local" / "share" / "monocle" / "plugins";
  }
  return {};
}

std::vector<PluginFolder> plugin_search_path(const std::vector<std::filesystem::path>& given,
                                             const std::string& given_origin) {
  std::vector<PluginFolder> folders;
  folders.reserve(given.size());
  for (const std::filesystem::path& folder : given) {
    folders.push_back(PluginFolder{folder, given_origin, true});
  }
  // NOLINTNEXTLINE(concurrency-mt-unsafe): the host never sets the environment
  if (const char* list = std::getenv("MONOCLE_PLUGIN_PATH"); list != nullptr) {
    std::string_view rest(list);
    while (!rest.empty()) {
      const size_t colon = rest.find(':');
      const std::string_view folder = rest.substr(0, colon);
      if (!folder.empty())
        folders.push_back(PluginFolder{std::string(folder), "MONOCLE_PLUGIN_PATH", false});
      if (colon == std::string_view::npos) break;
      rest.remove_prefix(colon + 1);
    }
  }
  if (const std::filesystem::path user = user_plugin_folder(); !user.empty()) {
    folders.push_back(PluginFolder{user, "the user folder", false});
  }
  folders.push_back(PluginFolder{default_plugin_folder(), "the shipped folder", false});
  return folders;
}

}  // namespace monocle
