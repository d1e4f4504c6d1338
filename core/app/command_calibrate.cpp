// `monocle calibrate-confidence`: fit what each agent's confidence means on
// labelled clips and write the calibration file the ontology references.
// (Named so that nobody takes it for camera calibration.)
#include "commands.hpp"
#include "default_config.hpp"
#include "options.hpp"

#include <monocle/eval/calibrate_confidence.hpp>

#include <fmt/format.h>

#include <cstdio>

namespace monocle::app {

namespace po = boost::program_options;

namespace {

std::string typed_command(const std::vector<std::string>& args) {
  std::string text = "monocle calibrate-confidence";
  for (const std::string& arg : args) {
    const bool plain = arg.find_first_of(" \t\"'\\$") == std::string::npos && !arg.empty();
    text += plain ? " " + arg : " '" + arg + "'";
  }
  return text;
}

}  // namespace

int calibrate_command(const std::vector<std::string>& args) {
  po::options_description description("monocle calibrate-confidence");
  // clang-format off
  description.add_options()
    ("help,h", "show this help")
    ("manifest,m", po::value<std::string>()->required(), "YAML list of labelled clips (eval/*.yaml)")
    ("out,o", po::value<std::string>()->required(), "the calibration file to write (YAML)")
    ("set", po::value<std::string>(), "only the manifest's clips of this set (e.g. train)")
    ("config,c", po::value<std::string>(),
     "ontology YAML file (default: ./monocle.yaml if there, else the installed default)")
    ("plugin-path", po::value<std::vector<std::string>>()->composing(),
     "a plugin folder searched first (repeatable; then MONOCLE_PLUGIN_PATH, the user's and the shipped folder)")
    ("least-bin", po::value<size_t>()->default_value(30), "least answers per isotonic bin")
    ("least-samples", po::value<size_t>()->default_value(100),
     "least answers to fit an agent (or one of its answers) at all")
    ("log-level", po::value<std::string>()->default_value("warn"),
     "trace | debug | info | warn | error | off");
  // clang-format on
  po::variables_map values;
  if (!parse_options("calibrate-confidence", args, description, values)) return kExitOk;

  CalibrateOptions options;
  options.manifest = values["manifest"].as<std::string>();
  options.out = values["out"].as<std::string>();
  options.config = choose_config(optional_text(values, "config"), false);
  options.plugin_paths = plugin_folders(values);
  if (values.count("set") > 0) options.set = values["set"].as<std::string>();
  options.fit.least_bin_count = std::max<size_t>(1, values["least-bin"].as<size_t>());
  options.fit.least_samples = std::max<size_t>(2, values["least-samples"].as<size_t>());
  options.log_level_from_command_line = true;
  options.command = typed_command(args);

  const CalibrateOutcome outcome = calibrate_confidence(options);
  std::fprintf(
      stderr, "fitted on %zu clip(s)%s\n", outcome.calibration.fitted_on.size(),
      outcome.skipped.empty() ? "" : fmt::format(", skipped {}", outcome.skipped.size()).c_str());
  std::fprintf(stderr, "%-22s %8s  %-22s %10s %10s\n", "agent", "answers", "chosen map", "held-out",
               "as stated");
  for (const auto& [agent, report] : outcome.agents) {
    const AgentCalibration* entry = outcome.calibration.find(agent);
    std::fprintf(stderr, "%-22s %8zu  %-22s %10s %10s\n", agent.c_str(), report.samples,
                 entry != nullptr ? report.choice.c_str() : "(too few answers)",
                 entry != nullptr ? fmt::format("{:.3f}", report.held_out_log_loss).c_str() : "-",
                 report.samples > 0 ? fmt::format("{:.3f}", report.stated_log_loss).c_str() : "-");
  }
  std::fprintf(stderr, "(log loss: lower is better; held-out = on clips each fit did not see)\n");
  std::fprintf(stderr, "fused: bias %.3f, weights", outcome.calibration.fused_bias);
  for (const AgentCalibration& entry : outcome.calibration.agents) {
    std::fprintf(stderr, " %s %.3f", entry.agent_id.c_str(), entry.fused_weight);
  }
  std::fprintf(stderr,
               "\nwrote %s; use it with 'calibration: %s' and 'arbiter: calibrated' or "
               "'fused' in the ontology's host section\n",
               options.out.string().c_str(), options.out.filename().string().c_str());
  return stop_signal() != 0 ? kExitSignalBase + stop_signal() : kExitOk;
}

}  // namespace monocle::app
