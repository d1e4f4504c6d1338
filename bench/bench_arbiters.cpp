// What deciding costs: the agents' reports of a real session on the bundled
// sample, recorded once, then decided again and again by each arbiter
// (most_confident, calibrated, fused), interleaved; prints the median CPU per
// decision and its share of the session's CPU per frame. A calibration costs
// next to nothing only if this says so (issue 10: under 1 % of a frame).
//
//   bench_arbiters [config.yaml] [calibration.yaml] [sample folder] [plugin folder] [repetitions]
//
// Defaults suit a build folder inside the source tree, run from the
// repository root: config/ontology.yaml, its calibration (else
// config/calibration.yaml), tests/data/sample, the host's plugin folder, 7.
#include "bench_stats.hpp"

#include <monocle/base/cpu_clock.hpp>
#include <monocle/decide/arbiter.hpp>
#include <monocle/ontology/ontology_parse.hpp>
#include <monocle/run/host_setup.hpp>
#include <monocle/run/session.hpp>

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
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
  const std::optional<fs::path> calibration_file =
      argc > 2 ? std::optional<fs::path>(argv[2]) : std::nullopt;
  const fs::path sample = argc > 3 ? fs::path(argv[3]) : fs::path("tests/data/sample");
  const std::optional<fs::path> plugins =
      argc > 4 ? std::optional<fs::path>(argv[4]) : std::nullopt;
  const int repetitions = argc > 5 ? std::max(1, std::stoi(argv[5])) : 7;
  spdlog::set_default_logger(spdlog::stderr_color_mt("bench"));
  spdlog::set_level(spdlog::level::warn);
  try {
    const monocle::PreparedHost host = monocle::prepare_host(monocle::HostSetupOptions{
        config, plugins ? std::vector<fs::path>{*plugins} : std::vector<fs::path>{}, std::nullopt,
        true});
    std::optional<monocle::ConfidenceCalibration> calibration = host.ontology.calibration;
    if (calibration_file || !calibration) {
      calibration = monocle::load_confidence_calibration(
          calibration_file.value_or("config/calibration.yaml"), "bench_arbiters");
    }

    // The reports, as the scheduler gave them on each frame of a real run.
    monocle::SourceOptions source;
    source.source = (sample / "video.avi").string();
    source.imu = sample / "imu.csv";
    std::vector<std::vector<monocle::AgentFrameReport>> frames;
    double session_cpu_s = 0.0;
    {
      monocle::SessionOptions options;
      options.camera = monocle::load_camera_file(sample / "camera.yaml").camera;
      monocle::Session session(host, monocle::open_frame_source(source), options);
      while (const monocle::FrameRecord* record = session.step()) frames.push_back(record->agents);
      session_cpu_s = session.finish().cpu_s;
    }
    const double frame_cpu_us =
        session_cpu_s * 1e6 / static_cast<double>(std::max<size_t>(frames.size(), 1));

    const std::array<monocle::ArbiterKind, 3> kinds{monocle::ArbiterKind::most_confident,
                                                    monocle::ArbiterKind::calibrated,
                                                    monocle::ArbiterKind::fused};
    constexpr int kPasses = 200;  // decisions enough to rise far above the clock's resolution
    std::array<std::vector<double>, 3> us_per_decision;
    uint64_t obstacles = 0;  // read, so the decisions are not optimised away
    for (int rep = 0; rep < repetitions; ++rep) {
      for (size_t k = 0; k < kinds.size(); ++k) {  // interleaved: load drift hits all
        monocle::HostSettings settings = host.ontology.host;
        settings.arbiter = kinds[k];
        const std::unique_ptr<monocle::Arbiter> arbiter =
            monocle::make_arbiter(settings, calibration);
        const double start = monocle::process_cpu_s();
        for (int pass = 0; pass < kPasses; ++pass) {
          for (size_t f = 0; f < frames.size(); ++f) {
            obstacles += arbiter->decide(f, frames[f]).obstacle ? 1U : 0U;
          }
        }
        const double spent = monocle::process_cpu_s() - start;
        us_per_decision[k].push_back(spent * 1e6 / static_cast<double>(kPasses * frames.size()));
      }
    }
    fmt::print(
        "bundled sample, {} frames, {} agents, session {:.0f} us CPU/frame; {} repetitions "
        "of {} passes, medians ({} obstacle decisions)\n\n",
        frames.size(), frames.empty() ? 0 : frames.front().size(), frame_cpu_us, repetitions,
        kPasses, obstacles);
    fmt::print(
        "| arbiter | CPU us/decision | share of a frame's CPU | ratio to most_confident |\n"
        "|---|---|---|---|\n");
    const double base = median(us_per_decision[0]);
    for (size_t k = 0; k < kinds.size(); ++k) {
      const double us = median(us_per_decision[k]);
      fmt::print("| {} | {:.2f} | {:.3f} % | {:.2f} |\n", monocle::arbiter_name(kinds[k]), us,
                 100.0 * us / frame_cpu_us, base > 0.0 ? us / base : 0.0);
    }
  } catch (const std::exception& error) {
    std::cerr << "bench_arbiters: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
