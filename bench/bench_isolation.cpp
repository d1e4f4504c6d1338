// What process isolation costs: the real session on the bundled sample
// (320x240) and on the same frames scaled to 640x480, with the shipped
// ontology in process and with every agent in its own child process
// (host.isolation: process), interleaved, several repetitions each. CPU is
// the host's own plus its reaped runners' (getrusage RUSAGE_SELF +
// RUSAGE_CHILDREN); per frame is (run of all frames - run of one frame) /
// (frames - 1), so the start-up (plugins, runners) is left out. Prints the
// median CPU and wall per frame and the ratios out / in side by side, then
// the start-up of one runner (what a restart costs beyond its backoff).
//
//   bench_isolation [config.yaml] [sample folder] [repetitions]
//
// Defaults suit a build folder inside the source tree, run from the
// repository root: config/ontology.yaml, tests/data/sample, 5 repetitions.
// The runner is found beside this executable (build/bin), as the host finds it.
#include "bench_stats.hpp"

#include <monocle/agent/agent_instance.hpp>
#include <monocle/messages/message_space.hpp>
#include <monocle/ontology/ontology_parse.hpp>
#include <monocle/output/run_summary.hpp>
#include <monocle/run/host_setup.hpp>
#include <monocle/run/run_session.hpp>

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

using monocle::bench::median;

double cpu_s(int who) {
  rusage usage{};
  getrusage(who, &usage);
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6;
  };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

std::string read_all(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The shipped ontology with every agent in a child process.
fs::path isolated_copy(const fs::path& config, const fs::path& work) {
  std::string text = read_all(config);
  const auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    if (at == std::string::npos)
      throw std::runtime_error(config.string() + " has no '" + from + "'");
    text.replace(at, from.size(), to);
  };
  replace("\nhost:\n", "\nhost:\n  isolation: process\n");
  const fs::path folder = fs::absolute(config).parent_path();
  if (text.find("calibration: calibration.yaml") != std::string::npos) {
    replace("calibration: calibration.yaml",
            "calibration: " + (folder / "calibration.yaml").string());
  }
  fs::path copy = work / "isolated.yaml";
  std::ofstream(copy) << text;
  return copy;
}

// The sample's frames scaled to `size`, same frame rate.
fs::path scaled_clip(const fs::path& video, const cv::Size& size, const fs::path& work) {
  cv::VideoCapture in(video.string());
  const double fps = in.get(cv::CAP_PROP_FPS);
  fs::path out = work / fmt::format("clip_{}x{}.avi", size.width, size.height);
  cv::VideoWriter writer(out.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, size);
  cv::Mat frame;
  cv::Mat scaled;
  while (in.read(frame)) {
    cv::resize(frame, scaled, size, 0, 0, cv::INTER_LINEAR);
    writer.write(scaled);
  }
  return out;
}

struct Cost {
  double cpu_s = 0.0;
  double wall_s = 0.0;
  uint64_t frames = 0;
};

Cost run_once(const fs::path& config, const fs::path& clip, const fs::path& sample,
              const monocle::CameraFile& camera, std::optional<uint64_t> max_frames,
              const fs::path& work) {
  monocle::RunOptions options;
  options.setup.config = config;
  options.source.source = clip.string();
  options.source.imu = sample / "imu.csv";
  options.session.camera = camera.camera;
  options.session.danger = camera.danger;
  options.session.max_frames = max_frames;
  options.out = (work / "decisions.jsonl").string();
  const double cpu_before = cpu_s(RUSAGE_SELF) + cpu_s(RUSAGE_CHILDREN);
  const Clock::time_point start = Clock::now();
  const monocle::RunSummary summary = monocle::run_session(options);
  Cost cost;
  cost.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  cost.cpu_s = cpu_s(RUSAGE_SELF) + cpu_s(RUSAGE_CHILDREN) - cpu_before;
  cost.frames = summary.frames;
  return cost;
}

// Starting one agent's runner: spawn, exec, load the plugin, create.
std::vector<std::pair<std::string, double>> runner_start_ms(const fs::path& config,
                                                            int repetitions) {
  monocle::HostSetupOptions setup;
  setup.config = config;
  const monocle::PreparedHost host = monocle::prepare_host(setup);
  std::vector<std::pair<std::string, double>> starts;
  for (const std::string& id : host.active_ids) {
    monocle::AgentSettings settings = *host.ontology.find_agent(id);
    settings.isolation = monocle::IsolationKind::process;
    std::vector<double> ms;
    for (int rep = 0; rep < repetitions; ++rep) {
      monocle::MessageSpace space;
      const Clock::time_point start = Clock::now();
      const monocle::AgentInstance agent(host.catalog.find(id), settings, space, 5);
      ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }
    starts.emplace_back(id, median(ms));
  }
  return starts;
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path config = argc > 1 ? fs::path(argv[1]) : fs::path("config/ontology.yaml");
  const fs::path sample = argc > 2 ? fs::path(argv[2]) : fs::path("tests/data/sample");
  const int repetitions = argc > 3 ? std::max(1, std::stoi(argv[3])) : 5;
  const fs::path work = fs::temp_directory_path() / "bench_isolation";
  fs::create_directories(work);
  spdlog::set_default_logger(spdlog::stderr_color_mt("bench"));
  spdlog::set_level(spdlog::level::err);

  try {
    const monocle::CameraFile camera = monocle::load_camera_file(sample / "camera.yaml", "bench");
    const fs::path isolated = isolated_copy(config, work);
    const std::vector<std::pair<std::string, fs::path>> clips = {
        {"320x240", sample / "video.avi"},
        {"640x480", scaled_clip(sample / "video.avi", {640, 480}, work)}};
    const std::vector<std::pair<std::string, fs::path>> modes = {{"in_process", config},
                                                                 {"process", isolated}};
    fmt::print(
        "bundled sample (150 frames; 640x480: the same frames scaled), shipped ontology, "
        "adaptive schedule, {} repetitions, medians\n\n",
        repetitions);
    fmt::print(
        "| size | CPU ms/frame in | CPU ms/frame out | CPU out/in | wall ms/frame in | wall "
        "ms/frame out | wall out/in |\n|---|---|---|---|---|---|---|\n");
    for (const auto& [size_name, clip] : clips) {
      std::vector<std::vector<double>> cpu(modes.size());
      std::vector<std::vector<double>> wall(modes.size());
      for (int rep = 0; rep < repetitions; ++rep) {
        for (size_t m = 0; m < modes.size(); ++m) {  // interleaved: load drift hits both
          const Cost one = run_once(modes[m].second, clip, sample, camera, 1, work);
          const Cost all = run_once(modes[m].second, clip, sample, camera, std::nullopt, work);
          const double frames = static_cast<double>(std::max<uint64_t>(all.frames, 2) - 1);
          cpu[m].push_back((all.cpu_s - one.cpu_s) * 1e3 / frames);
          wall[m].push_back((all.wall_s - one.wall_s) * 1e3 / frames);
        }
      }
      const double cpu_in = median(cpu[0]);
      const double cpu_out = median(cpu[1]);
      const double wall_in = median(wall[0]);
      const double wall_out = median(wall[1]);
      fmt::print("| {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} |\n", size_name,
                 cpu_in, cpu_out, cpu_in > 0 ? cpu_out / cpu_in : 0.0, wall_in, wall_out,
                 wall_in > 0 ? wall_out / wall_in : 0.0);
    }
    fmt::print(
        "\nstarting one agent's runner (spawn, load, create; a restart adds its backoff), "
        "median of {}\n\n| agent | ms |\n|---|---|\n",
        repetitions);
    for (const auto& [id, ms] : runner_start_ms(config, repetitions)) {
      fmt::print("| {} | {:.1f} |\n", id, ms);
    }
  } catch (const std::exception& error) {
    std::cerr << "bench_isolation: " << error.what() << "\n";
    return 1;
  }
  fs::remove_all(work);
  return 0;
}
