#include "monocle/run/host_setup.hpp"

#include "monocle/isolation/runner_process.hpp"
#include "monocle/ontology/ontology_bind.hpp"
#include "monocle/ontology/ontology_parse.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <map>

namespace monocle {
namespace {

std::vector<PluginFolder> search_path_for(const HostSetupOptions& options,
                                          const Ontology& ontology) {
  if (!options.plugin_paths.empty()) return plugin_search_path(options.plugin_paths);
  if (ontology.host.plugin_path.has_value()) {
    return plugin_search_path({*ontology.host.plugin_path}, "host.plugin_path");
  }
  return plugin_search_path({});
}

// The agents whose file the ontology names (agents.<id>.plugin).
std::map<std::string, std::filesystem::path> pinned_files(const Ontology& ontology) {
  std::map<std::string, std::filesystem::path> pinned;
  for (const AgentSettings* agent : ontology.enabled_agents()) {
    if (agent->plugin_file.has_value()) pinned.emplace(agent->id, *agent->plugin_file);
  }
  return pinned;
}

std::string describe(const std::vector<std::filesystem::path>& folders) {
  std::string text;
  for (const std::filesystem::path& folder : folders)
    text += (text.empty() ? "" : ", ") + folder.string();
  return text.empty() ? "(no plugin folder exists)" : text;
}

// The file has structural errors, but part of it could be read: check what
// was read against the plugins too, so the user sees every problem in one
// go (a misspelt host key and a parameter out of range, say), then fail.
[[noreturn]] void fail_with_every_problem(const OntologyError& error,
                                          const HostSetupOptions& options) {
  Diagnostics all = error.diagnostics();
  try {
    Ontology partial = error.partial();
    std::vector<std::string> wanted;
    for (const AgentSettings* agent : partial.enabled_agents()) wanted.push_back(agent->id);
    const PluginCatalog catalog =
        PluginCatalog::search(search_path_for(options, partial), wanted, pinned_files(partial));
    bind_agents(partial, catalog.schemas());
  } catch (const InputError& more) {
    for (const Diagnostic& diagnostic : more.diagnostics()) {
      const bool already = std::any_of(all.begin(), all.end(), [&](const Diagnostic& known) {
        return known.file == diagnostic.file && known.mark.line == diagnostic.mark.line &&
               known.mark.column == diagnostic.mark.column;
      });
      if (!already) all.push_back(diagnostic);
    }
  } catch (const std::exception& other) {
    spdlog::debug("ontology: could not check parameters after structural errors: {}", other.what());
  }
  std::stable_sort(all.begin(), all.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return a.mark.line != b.mark.line ? a.mark.line < b.mark.line : a.mark.column < b.mark.column;
  });
  throw InputError(std::move(all));
}

// An agent to run out of process needs the runner beside this executable;
// said before the first frame (and by `monocle check`), at the agent's line.
void check_runner_present(const Ontology& ontology, const std::vector<std::string>& active) {
  const std::filesystem::path runner = runner_executable();
  std::error_code error;
  if (std::filesystem::is_regular_file(runner, error)) return;
  Diagnostics problems;
  for (const std::string& id : active) {
    const AgentSettings* agent = ontology.find_agent(id);
    if (agent == nullptr || agent->isolation != IsolationKind::process) continue;
    problems.push_back(Diagnostic{ontology.file, agent->mark,
                                  "agent '" + id + "' has isolation: process, which needs " +
                                      runner.string() +
                                      "; it is missing (build the monocle-agent-runner target, "
                                      "or use isolation: in_process)"});
  }
  if (!problems.empty()) throw InputError(std::move(problems));
}

Ontology load_checked_ontology(const HostSetupOptions& options) {
  try {
    return load_ontology(options.config);
  } catch (const OntologyError& error) {
    fail_with_every_problem(error, options);
  }
}

}  // namespace

PreparedHost prepare_host(const HostSetupOptions& options) {
  Ontology ontology = load_checked_ontology(options);
  if (!options.log_level_from_command_line) {
    spdlog::set_level(spdlog::level::from_str(ontology.host.log_level));
  }

  std::vector<std::string> active;
  if (options.only.has_value()) {
    const auto it = std::find_if(ontology.agents.begin(), ontology.agents.end(),
                                 [&](const AgentSettings& a) { return a.id == *options.only; });
    if (it == ontology.agents.end()) {
      std::string known;
      for (const AgentSettings& agent : ontology.agents)
        known += (known.empty() ? "" : ", ") + agent.id;
      throw InputError({Diagnostic{options.config,
                                   {},
                                   "--only " + *options.only +
                                       ": no such agent in the ontology; "
                                       "agents listed there: " +
                                       known}});
    }
    // --only runs the agent alone even if the ontology disables it.
    for (AgentSettings& agent : ontology.agents) agent.enabled = agent.id == *options.only;
    active.push_back(*options.only);
  } else {
    for (const AgentSettings* agent : ontology.enabled_agents()) active.push_back(agent->id);
  }

  const std::vector<PluginFolder> search = search_path_for(options, ontology);
  const std::map<std::string, std::filesystem::path> pinned = pinned_files(ontology);
  PluginCatalog catalog = PluginCatalog::search(search, active, pinned);
  spdlog::info("plugins: searched {}", describe(catalog.folders()));
  const bool all_found = std::all_of(active.begin(), active.end(), [&](const std::string& id) {
    return catalog.find(id) != nullptr;
  });
  if (!all_found) {
    // Only on the error path: open every plugin so the error can list all the
    // agents that are really there, not just the ones the filter let through.
    catalog = PluginCatalog::search(search, std::nullopt, pinned);
  }

  try {
    bind_agents(ontology, catalog.schemas());
  } catch (const InputError& error) {
    Diagnostics all = error.diagnostics();
    // A missing agent is often a broken plugin: say which files failed and why.
    for (const PluginProblem& problem : catalog.problems()) {
      all.push_back(Diagnostic{problem.file, {}, problem.reason});
    }
    std::string searched;
    for (const PluginFolder& folder : search) {
      searched +=
          (searched.empty() ? "" : ", ") + folder.path.string() + " (" + folder.origin + ")";
    }
    all.push_back(Diagnostic{options.config,
                             {},
                             "plugins were looked for in " + searched +
                                 "; build the project, or add a folder with --plugin-path DIR "
                                 "or MONOCLE_PLUGIN_PATH"});
    throw InputError(std::move(all));
  }
  if (active.empty()) {
    throw InputError({Diagnostic{
        options.config, {}, "no agent is enabled; set enabled: true on at least one agent"}});
  }
  bind_calibration(ontology, catalog.schemas(), active);
  check_runner_present(ontology, active);
  return PreparedHost{std::move(ontology), std::move(catalog), std::move(active)};
}

}  // namespace monocle
