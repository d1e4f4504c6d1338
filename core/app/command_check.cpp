#include "commands.hpp"
#include "default_config.hpp"
#include "options.hpp"

#include <monocle/run/host_setup.hpp>

#include <iostream>

namespace monocle::app {

namespace po = boost::program_options;

int check_command(const std::vector<std::string>& args) {
  po::options_description description("monocle check");
  // clang-format off
  description.add_options()
    ("help,h", "show this help")
    ("config,c", po::value<std::string>(), "ontology YAML file (default: ./monocle.yaml if there, else the installed default)")
    ("plugin-path", po::value<std::vector<std::string>>()->composing(),
     "a plugin folder searched first (repeatable; then MONOCLE_PLUGIN_PATH, the user's and the shipped folder)")
    ("log-level", po::value<std::string>(),
     "trace | debug | info | warn | error | off (default: the ontology's host.log_level, "
     "warn when it sets none)");
  // clang-format on
  po::variables_map values;
  if (!parse_options("check", args, description, values)) return kExitOk;

  HostSetupOptions options;
  options.config = choose_config(optional_text(values, "config"), false);
  options.plugin_paths = plugin_folders(values);
  options.log_level_from_command_line = values.count("log-level") > 0;
  const PreparedHost host = prepare_host(options);

  std::cout << options.config.string() << ": ok; " << host.active_ids.size()
            << " agent(s) enabled from " << host.catalog.folder().string();
  if (host.catalog.folders().size() > 1) {
    std::cout << " (and " << host.catalog.folders().size() - 1 << " more folder(s) searched)";
  }
  std::cout << '\n';
  for (const std::string& id : host.active_ids) {
    const auto plugin = host.catalog.find(id);
    std::cout << "  " << id << ' ' << plugin->schema().version << "  ("
              << plugin->file().filename().string() << ")\n";
  }
  std::cout << "  arbiter " << arbiter_name(host.ontology.host.arbiter);
  if (host.ontology.calibration.has_value()) {
    const ConfidenceCalibration& calibration = *host.ontology.calibration;
    std::cout << ", calibration " << calibration.file.string() << " (" << calibration.agents.size()
              << " agent(s) calibrated, fitted on " << calibration.fitted_on.size() << " clip(s))";
  }
  std::cout << '\n';
  for (const PluginProblem& problem : host.catalog.problems()) {
    std::cout << "  warning: " << problem.file.string() << ": " << problem.reason << '\n';
  }
  return kExitOk;
}

}  // namespace monocle::app
