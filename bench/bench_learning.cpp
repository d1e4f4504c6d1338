// What learning costs: the real session on the bundled sample under the
// shipped ontology, and the same with the appearance_distance learner
// enabled (learning from the others' distances every frame), interleaved,
// several repetitions each; prints the median CPU per frame, the ratio to
// the shipped run, and the learner's own share of the frame (issue 10: under
// 10 % of a frame).
//
//   bench_learning [config.yaml] [sample folder] [plugin folder] [repetitions]
//
// Defaults suit a build folder inside the source tree, run from the
// repository root: config/ontology.yaml, tests/data/sample, the host's own
// plugin folder, 5 repetitions.
#include "bench_stats.hpp"

#include <monocle/ontology/ontology_parse.hpp>
#include <monocle/output/run_summary.hpp>
#include <monocle/run/run_session.hpp>

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using monocle::bench::median;

// The ontology's text with the learner's `enabled: false` turned on, written
// beside a copy of the files it references (its calibration).
fs::path learning_ontology(const fs::path& config, const fs::path& work) {
  std::ifstream in(config);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const size_t agent = yaml.find("  appearance_distance:");
  const size_t enabled = agent == std::string::npos ? agent : yaml.find("enabled: false", agent);
  if (enabled == std::string::npos) {
    throw std::runtime_error(config.string() + " has no disabled appearance_distance entry");
  }
  yaml.replace(enabled, 14, "enabled: true ");
  for (const auto& entry : fs::directory_iterator(config.parent_path())) {
    if (entry.is_regular_file())
      fs::copy_file(entry.path(), work / entry.path().filename(),
                    fs::copy_options::overwrite_existing);
  }
  fs::path out = work / "learning.yaml";
  std::ofstream(out) << yaml;
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path config = argc > 1 ? fs::path(argv[1]) : fs::path("config/ontology.yaml");
  const fs::path sample = argc > 2 ? fs::path(argv[2]) : fs::path("tests/data/sample");
  const std::optional<fs::path> plugins =
      argc > 3 ? std::optional<fs::path>(argv[3]) : std::nullopt;
  const int repetitions = argc > 4 ? std::max(1, std::stoi(argv[4])) : 5;
  const fs::path work = fs::temp_directory_path() / "bench_learning";
  fs::create_directories(work);
  spdlog::set_default_logger(spdlog::stderr_color_mt("bench"));
  spdlog::set_level(spdlog::level::warn);

  std::vector<std::pair<std::string, fs::path>> variants;
  std::vector<std::vector<double>> cpu_ms(2);
  std::vector<double> learner_ms;
  uint64_t frames = 0;
  try {
    variants = {{"shipped (3 agents)", config},
                {"+ appearance_distance learning", learning_ontology(config, work)}};
    for (int rep = 0; rep < repetitions; ++rep) {
      for (size_t v = 0; v < variants.size(); ++v) {  // interleaved: load drift hits both
        monocle::RunOptions options;
        options.setup.config = variants[v].second;
        if (plugins) options.setup.plugin_paths.push_back(*plugins);
        options.source.source = (sample / "video.avi").string();
        options.source.imu = sample / "imu.csv";
        options.session.camera = monocle::load_camera_file(sample / "camera.yaml").camera;
        options.out = (work / "decisions.jsonl").string();
        const monocle::RunSummary summary = monocle::run_session(options);
        frames = summary.frames;
        const double per_frame = 1e3 / static_cast<double>(std::max<uint64_t>(summary.frames, 1));
        cpu_ms[v].push_back(summary.cpu_s * per_frame);
        for (const monocle::AgentRunStats& agent : summary.agents) {
          if (agent.id == "appearance_distance") {
            learner_ms.push_back((agent.confidence_cpu_ms + agent.process_cpu_ms) /
                                 static_cast<double>(std::max<uint64_t>(summary.frames, 1)));
          }
        }
      }
    }
  } catch (const std::exception& error) {
    std::cerr << "bench_learning: " << error.what() << "\n";
    return 1;
  }
  fs::remove_all(work);

  fmt::print("bundled sample, {} frames, {} repetitions, medians\n\n", frames, repetitions);
  fmt::print("| run | CPU ms/frame | CPU ratio to shipped |\n|---|---|---|\n");
  const double shipped = median(cpu_ms[0]);
  for (size_t v = 0; v < variants.size(); ++v) {
    fmt::print("| {} | {:.2f} | {:.2f} |\n", variants[v].first, median(cpu_ms[v]),
               shipped > 0.0 ? median(cpu_ms[v]) / shipped : 0.0);
  }
  fmt::print("\nthe learner's own calls: {:.2f} ms/frame, {:.1f} % of the learning run's frame\n",
             median(learner_ms),
             median(cpu_ms[1]) > 0.0 ? 100.0 * median(learner_ms) / median(cpu_ms[1]) : 0.0);
  return 0;
}
