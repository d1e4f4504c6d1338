// `monocle eval`: the system against each agent alone and the all-threads
// baseline, on the clips of a manifest, scored against their labels.
#include "commands.hpp"
#include "default_config.hpp"
#include "options.hpp"

#include <monocle/eval/report.hpp>
#include <monocle/eval/runner.hpp>

#include <fmt/format.h>
#include <boost/algorithm/string/classification.hpp>
#include <boost/algorithm/string/split.hpp>

#include <algorithm>
#include <cstdio>

namespace monocle::app {

namespace po = boost::program_options;

int eval_command(const std::vector<std::string>& args) {
  po::options_description description("monocle eval");
  // clang-format off
  description.add_options()
    ("help,h", "show this help")
    ("manifest,m", po::value<std::string>()->required(), "YAML list of clips (eval/*.yaml)")
    ("out,o", po::value<std::string>()->required(), "folder for report.json, report.md, decisions, pictures")
    ("config,c", po::value<std::string>(),
     "ontology YAML file (default: ./monocle.yaml if there, else the installed default)")
    ("plugin-path", po::value<std::vector<std::string>>()->composing(),
     "a plugin folder searched first (repeatable; then MONOCLE_PLUGIN_PATH, the user's and the shipped folder)")
    ("modes", po::value<std::string>()->default_value("adaptive,single,all-threads"),
     "comma list: adaptive, all-threads, sequential, single (each agent alone), "
     "only:<agent id>, "
     "arbiter:<most_confident|calibrated|fused>")
    ("set", po::value<std::string>(), "only the manifest's clips of this set (e.g. report)")
    ("no-pictures", "skip the confidence plots and contact sheets")
    ("learned-state", po::value<std::string>(),
     "folder where agents keep what they learn, carried from clip to clip (DIR/<agent id>/)")
    ("log-level", po::value<std::string>()->default_value("warn"),
     "trace | debug | info | warn | error | off");
  // clang-format on
  po::variables_map values;
  if (!parse_options("eval", args, description, values)) return kExitOk;

  EvalOptions options;
  options.manifest = values["manifest"].as<std::string>();
  options.out_dir = values["out"].as<std::string>();
  options.config = choose_config(optional_text(values, "config"), false);
  options.plugin_paths = plugin_folders(values);
  options.modes.clear();
  boost::split(options.modes, values["modes"].as<std::string>(), boost::is_any_of(","),
               boost::token_compress_on);
  std::erase(options.modes, std::string());
  options.pictures = values.count("no-pictures") == 0;
  if (values.count("set") > 0) options.set = values["set"].as<std::string>();
  if (values.count("learned-state") > 0) {
    options.learned_state = values["learned-state"].as<std::string>();
  }
  // --log-level (default warn) is the eval's, not the ontology's host.log_level.
  options.log_level_from_command_line = true;

  const EvalReport report = run_evaluation(options);
  const OverallSummary overall = summarize(report);
  for (const ModeTally& tally : overall.modes) {
    std::fprintf(stderr, "%-28s scenarios detected %d / %d, %.2f CPU ms/frame\n",
                 tally.mode.c_str(), tally.detected, tally.scored,
                 tally.frames > 0 ? tally.cpu_ms / static_cast<double>(tally.frames) : 0.0);
  }
  std::fprintf(stderr, "report: %s\n", (options.out_dir / "report.md").string().c_str());
  // A manifest whose clips are all missing measured nothing: an error, not
  // an empty report that reads like a result (the generated suite is made
  // by scenegen, the real clips live beside the repository).
  const bool every_clip_skipped =
      !report.clips.empty() &&
      std::all_of(report.clips.begin(), report.clips.end(),
                  [](const ClipResult& clip) { return clip.skipped.has_value(); });
  if (every_clip_skipped) {
    std::fprintf(stderr,
                 "%s: error: none of its %zu clips could be run (the first: %s); make the "
                 "generated suite with 'build/bin/scenegen --out build/scenarios', or check "
                 "that ../shared/data is beside the repository\n",
                 options.manifest.string().c_str(), report.clips.size(),
                 report.clips.front().skipped->c_str());
    return kExitBadInput;
  }
  // Interrupted: the report holds the clips finished so far; say so the way
  // `monocle run` does (128 + the signal, as shells report it).
  if (const int signal = stop_signal(); signal != 0) return kExitSignalBase + signal;
  return kExitOk;
}

}  // namespace monocle::app
