#include "monocle/plugin/plugin_catalog.hpp"

#include "monocle/base/diagnostics.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <map>

namespace monocle {
namespace {

constexpr std::string_view kConventionPrefix = "monocle_agent_";

// The agent id a file's name promises, if it follows monocle_agent_<id>.so.
std::optional<std::string> conventional_id(const std::filesystem::path& file) {
  const std::string stem = file.stem().string();
  if (stem.rfind(kConventionPrefix, 0) != 0 || stem.size() == kConventionPrefix.size()) {
    return std::nullopt;
  }
  return stem.substr(kConventionPrefix.size());
}

std::vector<std::filesystem::path> shared_objects_in(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.path().extension() == ".so") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

std::filesystem::path default_plugin_folder() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path bin = ec ? std::filesystem::current_path() : exe.parent_path();
  return (bin / ".." / "lib" / "monocle" / "plugins").lexically_normal();
}

PluginCatalog PluginCatalog::scan(const std::filesystem::path& folder,
                                  const std::optional<std::vector<std::string>>& wanted) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) {
    throw InputError({Diagnostic{folder,
                                 {},
                                 "plugin folder does not exist; build the project, or pass "
                                 "--plugin-path DIR (or host.plugin_path in the ontology)"}});
  }
  PluginCatalog catalog;
  catalog.folder_ = std::filesystem::absolute(folder).lexically_normal();
  spdlog::debug("plugins: scanning {}", catalog.folder_.string());

  std::map<std::string, std::filesystem::path> owner_of_id;
  for (const std::filesystem::path& file : shared_objects_in(catalog.folder_)) {
    if (wanted.has_value()) {
      const std::optional<std::string> id = conventional_id(file);
      if (id.has_value() && std::find(wanted->begin(), wanted->end(), *id) == wanted->end()) {
        spdlog::debug("plugin {}: skipped, agent '{}' is not enabled", file.string(), *id);
        continue;
      }
    }
    try {
      std::shared_ptr<const PluginLibrary> plugin = PluginLibrary::load(file);
      const std::string& id = plugin->schema().id;
      if (const auto [it, inserted] = owner_of_id.emplace(id, file); !inserted) {
        catalog.problems_.push_back({file, "declares agent id '" + id + "', already declared by " +
                                               it->second.string() +
                                               "; remove one of the two files"});
        spdlog::warn("plugin {}: duplicate agent id '{}' (first in {})", file.string(), id,
                     it->second.string());
        continue;
      }
      catalog.plugins_.push_back(std::move(plugin));
    } catch (const PluginLoadError& error) {
      spdlog::warn("plugin {}", error.what());
      catalog.problems_.push_back(
          {file, std::string(to_string(error.failure())) + ": " + error.detail()});
    }
  }
  spdlog::debug("plugins: {} usable, {} with problems in {}", catalog.plugins_.size(),
                catalog.problems_.size(), catalog.folder_.string());
  return catalog;
}

std::shared_ptr<const PluginLibrary> PluginCatalog::find(const std::string& agent_id) const {
  for (const auto& plugin : plugins_) {
    if (plugin->schema().id == agent_id) return plugin;
  }
  return nullptr;
}

std::vector<AgentSchema> PluginCatalog::schemas() const {
  std::vector<AgentSchema> schemas;
  schemas.reserve(plugins_.size());
  for (const auto& plugin : plugins_) schemas.push_back(plugin->schema());
  return schemas;
}

}  // namespace monocle
