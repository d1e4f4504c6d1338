// Discovery: every shared library in the plugin folder, loaded and checked,
// plus the problems found with the ones that could not be used.
#ifndef MONOCLE_PLUGIN_PLUGIN_CATALOG_HPP
#define MONOCLE_PLUGIN_PLUGIN_CATALOG_HPP

#include "monocle/plugin/plugin_library.hpp"

#include <filesystem>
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

  [[nodiscard]] const std::filesystem::path& folder() const noexcept { return folder_; }
  [[nodiscard]] const std::vector<std::shared_ptr<const PluginLibrary>>& plugins() const noexcept {
    return plugins_;
  }
  [[nodiscard]] const std::vector<PluginProblem>& problems() const noexcept { return problems_; }
  [[nodiscard]] std::shared_ptr<const PluginLibrary> find(const std::string& agent_id) const;
  [[nodiscard]] std::vector<AgentSchema> schemas() const;

 private:
  std::filesystem::path folder_;
  std::vector<std::shared_ptr<const PluginLibrary>> plugins_;
  std::vector<PluginProblem> problems_;
};

// The folder the build (or an install) puts plugins in: <exe>/../lib/monocle/plugins.
std::filesystem::path default_plugin_folder();

}  // namespace monocle

#endif
