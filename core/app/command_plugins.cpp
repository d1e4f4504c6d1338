#include "commands.hpp"
#include "options.hpp"

#include <monocle/base/diagnostics.hpp>
#include <monocle/plugin/plugin_catalog.hpp>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <string>
#include <vector>

namespace monocle::app {

namespace po = boost::program_options;

namespace {

// What an agent reads of a frame (ABI revision 4), by name: the gray plane
// always, then its declared extras.
std::vector<std::string> reads_names(uint32_t reads) {
  std::vector<std::string> names{"gray"};
  if ((reads & MONOCLE_READS_COLOUR) != 0) names.emplace_back("colour");
  if ((reads & MONOCLE_READS_SMALL_GRAY) != 0) names.emplace_back("small_gray");
  return names;
}

std::string describe_range(const ParamSpec& param) {
  switch (param.type) {
    case MONOCLE_PARAM_BOOL:
      return param.default_number != 0.0 ? "true" : "false";
    case MONOCLE_PARAM_CHOICE:
      return fmt::format("{} (one of {})", param.default_text, fmt::join(param.choices, ", "));
    default:
      return fmt::format("{:g} in [{:g}, {:g}]{}", param.default_number, param.min, param.max,
                         param.unit.empty() ? "" : " " + param.unit);
  }
}

nlohmann::json to_json(const AgentSchema& schema) {
  nlohmann::json params = nlohmann::json::array();
  for (const ParamSpec& param : schema.params) {
    nlohmann::json entry = {{"key", param.key},
                            {"type", param_type_name(param.type)},
                            {"unit", param.unit},
                            {"help", param.help}};
    if (param.type == MONOCLE_PARAM_CHOICE) {
      entry["default"] = param.default_text;
      entry["choices"] = param.choices;
    } else {
      entry["default"] = param.default_number;
      entry["min"] = param.min;
      entry["max"] = param.max;
    }
    params.push_back(std::move(entry));
  }
  return {{"id", schema.id},
          {"name", schema.name},
          {"version", schema.version},
          {"abi", schema.abi_version},
          {"reads", reads_names(schema.reads)},
          {"file", schema.library.string()},
          {"description", schema.description},
          {"params", params}};
}

}  // namespace

int plugins_command(const std::vector<std::string>& args) {
  po::options_description description("monocle plugins");
  // clang-format off
  description.add_options()
    ("help,h", "show this help")
    ("agent", po::value<std::string>(), "show only the plugin of this agent id (also: monocle plugins ID)")
    ("plugin-path", po::value<std::vector<std::string>>()->composing(),
     "a plugin folder searched first (repeatable; then MONOCLE_PLUGIN_PATH, the user's and the shipped folder)")
    ("json", "print as JSON")
    ("log-level", po::value<std::string>()->default_value("warn"),
     "trace | debug | info | warn | error | off");
  // clang-format on
  po::positional_options_description positional;
  positional.add("agent", 1);
  po::variables_map values;
  if (!parse_options("plugins", args, description, values, &positional)) return kExitOk;

  const PluginCatalog catalog = PluginCatalog::search(plugin_search_path(plugin_folders(values)));
  std::vector<std::shared_ptr<const PluginLibrary>> shown = catalog.plugins();
  if (const std::optional<std::string> agent = optional_text(values, "agent")) {
    const std::shared_ptr<const PluginLibrary> plugin = catalog.find(*agent);
    if (plugin == nullptr) {
      std::vector<std::string> ids;
      for (const auto& found : catalog.plugins()) ids.push_back(found->schema().id);
      throw InputError({Diagnostic{
          catalog.folder(),
          {},
          fmt::format("no plugin provides agent '{}'; agents found: {}", *agent,
                      ids.empty() ? "none" : fmt::format("{}", fmt::join(ids, ", ")))}});
    }
    shown = {plugin};
  }
  if (values.count("json") > 0) {
    nlohmann::json folders = nlohmann::json::array();
    for (const std::filesystem::path& folder : catalog.folders())
      folders.push_back(folder.string());
    nlohmann::json out = {{"folder", catalog.folder().string()},
                          {"folders", folders},
                          {"plugins", nlohmann::json::array()},
                          {"problems", nlohmann::json::array()}};
    for (const auto& plugin : shown) out["plugins"].push_back(to_json(plugin->schema()));
    for (const PluginProblem& problem : catalog.problems()) {
      out["problems"].push_back({{"file", problem.file.string()}, {"reason", problem.reason}});
    }
    std::cout << out.dump(2) << '\n';
    return catalog.problems().empty() ? kExitOk : kExitFailure;
  }
  std::cout << "plugins in";
  for (const std::filesystem::path& folder : catalog.folders()) std::cout << ' ' << folder.string();
  std::cout << ":\n";
  for (const auto& plugin : shown) {
    const AgentSchema& schema = plugin->schema();
    std::cout << fmt::format("\n{} {} (ABI {}) - {}\n  {}\n  reads: {}\n  file: {}\n", schema.id,
                             schema.version, schema.abi_version, schema.name, schema.description,
                             fmt::join(reads_names(schema.reads), ", "), schema.library.string());
    for (const ParamSpec& param : schema.params) {
      std::cout << fmt::format("    {:<24} {:<7} {}\n      {}\n", param.key,
                               param_type_name(param.type), describe_range(param), param.help);
    }
  }
  for (const PluginProblem& problem : catalog.problems()) {
    std::cout << "\nproblem: " << problem.file.string() << ": " << problem.reason << '\n';
  }
  return catalog.problems().empty() ? kExitOk : kExitFailure;
}

}  // namespace monocle::app
