#include "monocle/plugin/plugin_catalog.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/base/install_layout.hpp"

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
  return (installed_bin_folder() / ".." / "lib" / "monocle" / "plugins").lexically_normal();
}

namespace {

bool is_wanted(const std::optional<std::vector<std::string>>& wanted, const std::string& id) {
  return !wanted.has_value() || std::find(wanted->begin(), wanted->end(), id) != wanted->end();
}

std::string pin_hint(const std::string& id) {
  return "remove one of the two files, or say which provides it with 'plugin: FILE' in agent '" +
         id + "' of the ontology";
}

}  // namespace

PluginCatalog PluginCatalog::scan(const std::filesystem::path& folder,
                                  const std::optional<std::vector<std::string>>& wanted) {
  return search({PluginFolder{folder, "--plugin-path", true}}, wanted);
}

PluginCatalog PluginCatalog::search(const std::vector<PluginFolder>& search,
                                    const std::optional<std::vector<std::string>>& wanted,
                                    const std::map<std::string, std::filesystem::path>& pinned) {
  PluginCatalog catalog;
  std::map<std::string, std::filesystem::path> owner_of_id;
  Diagnostics conflicts;

  for (const auto& [id, file] : pinned) {
    std::shared_ptr<const PluginLibrary> plugin;
    try {
      plugin = PluginLibrary::load(file);
    } catch (const PluginLoadError& error) {
      throw InputError(
          {Diagnostic{file,
                      {},
                      "the ontology pins agent '" + id + "' to this file, but " +
                          std::string(to_string(error.failure())) + ": " + error.detail()}});
    }
    if (plugin->schema().id != id) {
      throw InputError(
          {Diagnostic{file,
                      {},
                      "the ontology pins agent '" + id + "' to this file, but it provides agent '" +
                          plugin->schema().id + "'"}});
    }
    spdlog::info("plugin {}: agent '{}', pinned by the ontology", file.string(), id);
    owner_of_id.emplace(id, file);
    catalog.plugins_.push_back(std::move(plugin));
  }

  for (const PluginFolder& entry : search) {
    std::error_code ec;
    if (!std::filesystem::is_directory(entry.path, ec)) {
      if (entry.required) {
        throw InputError({Diagnostic{entry.path,
                                     {},
                                     "plugin folder does not exist; build the project, or pass "
                                     "--plugin-path DIR (or host.plugin_path in the ontology)"}});
      }
      spdlog::debug("plugins: {} ({}) does not exist, skipped", entry.path.string(), entry.origin);
      continue;
    }
    // By its canonical path: the same folder reached twice (given and
    // shipped, say), or through a symbolic link, is scanned once, not
    // taken for a second folder that provides every agent again.
    std::filesystem::path folder = std::filesystem::canonical(entry.path, ec);
    if (ec) folder = std::filesystem::absolute(entry.path).lexically_normal();
    if (std::find(catalog.folders_.begin(), catalog.folders_.end(), folder) !=
        catalog.folders_.end()) {
      continue;
    }
    catalog.folders_.push_back(folder);
    spdlog::debug("plugins: scanning {} ({})", folder.string(), entry.origin);
    for (const std::filesystem::path& file : shared_objects_in(folder)) {
      const std::optional<std::string> conventional = conventional_id(file);
      if (conventional.has_value() &&
          (!is_wanted(wanted, *conventional) || pinned.contains(*conventional))) {
        spdlog::debug("plugin {}: skipped, agent '{}' is not enabled or is pinned elsewhere",
                      file.string(), *conventional);
        continue;
      }
      try {
        std::shared_ptr<const PluginLibrary> plugin = PluginLibrary::load(file);
        const std::string& id = plugin->schema().id;
        if (pinned.contains(id)) continue;
        if (const auto [it, inserted] = owner_of_id.emplace(id, file); !inserted) {
          const bool same_folder = it->second.parent_path() == file.parent_path();
          if (!same_folder && wanted.has_value() && is_wanted(wanted, id)) {
            conflicts.push_back(Diagnostic{file,
                                           {},
                                           "declares agent id '" + id + "', which " +
                                               it->second.string() +
                                               " (searched first) provides too; " + pin_hint(id)});
          } else if (is_wanted(wanted, id)) {
            catalog.problems_.push_back({file, "declares agent id '" + id +
                                                   "', already declared by " + it->second.string() +
                                                   "; " + pin_hint(id)});
            spdlog::warn("plugin {}: duplicate agent id '{}' (first in {})", file.string(), id,
                         it->second.string());
          }
          continue;
        }
        catalog.plugins_.push_back(std::move(plugin));
      } catch (const PluginLoadError& error) {
        spdlog::warn("plugin {}", error.what());
        catalog.problems_.push_back(
            {file, std::string(to_string(error.failure())) + ": " + error.detail()});
      }
    }
  }
  if (!conflicts.empty()) throw InputError(std::move(conflicts));
  catalog.folder_ = catalog.folders_.empty() ? std::filesystem::path() : catalog.folders_.front();
  spdlog::debug("plugins: {} usable, {} with problems in {} folder(s)", catalog.plugins_.size(),
                catalog.problems_.size(), catalog.folders_.size());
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
