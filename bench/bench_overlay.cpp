// What the overlay video costs: the real session on the bundled sample, run
// plain and with --overlay (.mp4 and .avi), interleaved, several repetitions
// each; prints the median CPU per frame and the ratio overlay / plain.
//
//   bench_overlay [config.yaml] [sample folder] [plugin folder] [repetitions]
//
// Defaults suit a build folder inside the source tree, run from the
// repository root: config/ontology.yaml, tests/data/sample, the host's own
// plugin folder, 5 repetitions.
#include "bench_stats.hpp"

#include <monocle/output/run_summary.hpp>
#include <monocle/run/run_session.hpp>

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using monocle::bench::median;

}  // namespace

int main(int argc, char** argv) {
  const fs::path config = argc > 1 ? fs::path(argv[1]) : fs::path("config/ontology.yaml");
  const fs::path sample = argc > 2 ? fs::path(argv[2]) : fs::path("tests/data/sample");
  const std::optional<fs::path> plugins =
      argc > 3 ? std::optional<fs::path>(argv[3]) : std::nullopt;
  const int repetitions = argc > 4 ? std::max(1, std::stoi(argv[4])) : 5;
  const fs::path work = fs::temp_directory_path() / "bench_overlay";
  fs::create_directories(work);
  spdlog::set_default_logger(spdlog::stderr_color_mt("bench"));
  spdlog::set_level(spdlog::level::warn);

  // name, overlay file ("" = none)
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"plain", ""}, {"--overlay .mp4", "overlay.mp4"}, {"--overlay .avi", "overlay.avi"}};
  std::vector<std::vector<double>> cpu_ms(variants.size());
  std::vector<std::vector<double>> fps(variants.size());
  uint64_t frames = 0;
  try {
    for (int rep = 0; rep < repetitions; ++rep) {
      for (size_t v = 0; v < variants.size(); ++v) {  // interleaved: load drift hits all
        monocle::RunOptions options;
        options.setup.config = config;
        if (plugins) options.setup.plugin_paths.push_back(*plugins);
        options.source.source = (sample / "video.avi").string();
        options.source.imu = sample / "imu.csv";
        options.out = (work / "decisions.jsonl").string();
        if (!variants[v].second.empty()) options.overlay = work / variants[v].second;
        const monocle::RunSummary summary = monocle::run_session(options);
        frames = summary.frames;
        cpu_ms[v].push_back(summary.cpu_s * 1e3 /
                            static_cast<double>(std::max<uint64_t>(summary.frames, 1)));
        fps[v].push_back(summary.fps);
      }
    }
  } catch (const std::exception& error) {
    std::cerr << "bench_overlay: " << error.what() << "\n";
    return 1;
  }
  fs::remove_all(work);

  fmt::print("bundled sample, {} frames, {} repetitions, medians\n\n", frames, repetitions);
  fmt::print("| run | CPU ms/frame | fps | CPU ratio to plain |\n|---|---|---|---|\n");
  const double plain = median(cpu_ms[0]);
  for (size_t v = 0; v < variants.size(); ++v) {
    fmt::print("| {} | {:.2f} | {:.0f} | {:.2f} |\n", variants[v].first, median(cpu_ms[v]),
               median(fps[v]), plain > 0.0 ? median(cpu_ms[v]) / plain : 0.0);
  }
  return 0;
}
