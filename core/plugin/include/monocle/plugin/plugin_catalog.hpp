// Discovery: every shared library in the plugin folder, loaded and checked,
// plus the problems found with the ones that could not be used.
#ifndef MONOCLE_PLUGIN_PLUGIN_CATALOG_HPP
#define MONOCLE_PLUGIN_PLUGIN_CATALOG_HPP

#include "monocle/plugin/plugin_library.hpp"
#include "monocle/plugin/plugin_search_path.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

struct PluginProblem {
  std::filesystem::path file;
  std::string reason;  // human-readable, says what to do
};

class PluginCatalog {
 public:
  // Scans `folder` (not recursively) for *.so files in name order and loads
  // them. With `wanted` set, a file named by the convention
  // monocle_agent_<id>.so whose <id> is not wanted is skipped unopened, so
  // only enabled agents' code is ever loaded; a file with any other name has
  // to be opened to learn which agent it holds. A file that fails to load, or
  // that declares an agent id another file already declared, becomes a
  // problem; the rest are usable. Throws InputError when the folder is missing.
  static PluginCatalog scan(const std::filesystem::path& folder,
                            const std::optional<std::vector<std::string>>& wanted = std::nullopt);

  // Scans every folder of `search` in order (plugin_search_path.hpp), the
  // files of `pinned` (agent id -> the file that must provide it) first. A
  // required folder that is missing, a pinned file that does not load or
  // provides another id, and a wanted agent id found in files of two folders
  // throw InputError naming the files; the same id twice without `wanted` (a
  // listing) is a problem, the first found kept.
  static PluginCatalog search(const std::vector<PluginFolder>& search,
                              const std::optional<std::vector<std::string>>& wanted = std::nullopt,
                              const std::map<std::string, std::filesystem::path>& pinned = {});

  // The first folder searched that exists (for messages).
  [[nodiscard]] const std::filesystem::path& folder() const noexcept { return folder_; }
  // Every folder searched that exists, in search order.
  [[nodiscard]] const std::vector<std::filesystem::path>& folders() const noexcept {
    return folders_;
  }
  [[nodiscard]] const std::vector<std::shared_ptr<const PluginLibrary>>& plugins() const noexcept {
    return plugins_;
  }
  [[nodiscard]] const std::vector<PluginProblem>& problems() const noexcept { return problems_; }
  [[nodiscard]] std::shared_ptr<const PluginLibrary> find(const std::string& agent_id) const;
  [[nodiscard]] std::vector<AgentSchema> schemas() const;

 private:
  std::filesystem::path folder_;
  std::vector<std::filesystem::path> folders_;
  std::vector<std::shared_ptr<const PluginLibrary>> plugins_;
  std::vector<PluginProblem> problems_;
};

// The folder the build (or an install) puts plugins in:
// <bin>/../lib/monocle/plugins, <bin> the installed_bin_folder() (base/install_layout.hpp).
std::filesystem::path default_plugin_folder();

}  // namespace monocle

#endif
