// Adaptive against all-threads on every real clip: the paper's CPU claim,
// measured. Runs the real session (source, agents, arbiter, JSONL) with
// both schedules, interleaved, several repetitions each, and prints medians.
//
//   bench_schedules [config.yaml] [data folder] [plugin folder] [repetitions]
//
// Defaults suit a build folder inside the source tree: config/ontology.yaml,
// /work/shared/data, the host's own plugin folder, 3 repetitions.
#include "bench_stats.hpp"

#include <monocle/output/run_summary.hpp>
#include <monocle/run/run_session.hpp>
#include <monocle/schedule/scheduler_factory.hpp>

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Clip {
  std::string name;
  monocle::SourceOptions source;
  fs::path labels;  // labels.csv, may be absent
};

struct Outcome {
  double cpu_ms_per_frame = 0.0;    // whole process: decode, agents, arbiter, output
  double agent_ms_per_frame = 0.0;  // agents' own thread CPU: checks + estimates
  double fps = 0.0;
  uint64_t frames = 0;
  std::vector<std::pair<std::string, uint64_t>> runs;  // full estimations per agent
  std::vector<bool> obstacle;                          // the decision, per frame
};

std::vector<Clip> clips_in(const fs::path& data) {
  std::vector<Clip> clips;
  Clip castle{"castle_simu", {}, data / "castle_simu" / "labels.csv"};
  castle.source.source = (data / "castle_simu" / "frames").string();
  castle.source.fps = 10.0;  // no IMU: orientation unknown
  clips.push_back(castle);
  Clip cube{"visp_cube_floor", {}, data / "visp_cube_floor" / "labels.csv"};
  cube.source.source = (data / "visp_cube_floor" / "frames").string();
  cube.source.fps = 25.0;
  cube.source.fixed_pitch_deg = -45.0F;
  clips.push_back(cube);
  Clip cup{"cup_plain_wall", {}, {}};
  cup.source.source = (data / "cup_plain_wall" / "cup.mp4").string();
  clips.push_back(cup);
  std::erase_if(clips, [](const Clip& clip) { return !fs::exists(clip.source.source); });
  return clips;
}

Outcome run_once(const Clip& clip, monocle::ScheduleKind schedule, const fs::path& config,
                 const std::optional<fs::path>& plugins, const fs::path& out) {
  monocle::RunOptions options;
  options.setup.config = config;
  if (plugins) options.setup.plugin_paths.push_back(*plugins);
  options.source = clip.source;
  options.session.schedule = schedule;
  options.out = out.string();
  const monocle::RunSummary summary = monocle::run_session(options);

  Outcome outcome;
  outcome.frames = summary.frames;
  const double frames = static_cast<double>(std::max<uint64_t>(summary.frames, 1));
  outcome.cpu_ms_per_frame = summary.cpu_s * 1e3 / frames;
  outcome.fps = summary.fps;
  double agent_ms = 0.0;
  for (const monocle::AgentRunStats& agent : summary.agents) {
    outcome.runs.emplace_back(agent.id, agent.runs);
    agent_ms += agent.confidence_cpu_ms + agent.process_cpu_ms;
  }
  outcome.agent_ms_per_frame = agent_ms / frames;
  std::ifstream lines(out);
  std::string line;
  while (std::getline(lines, line)) {
    outcome.obstacle.push_back(nlohmann::json::parse(line).at("obstacle").get<bool>());
  }
  return outcome;
}

using monocle::bench::median;

// Ground truth where the clip defines it: frame -> obstacle.
std::map<size_t, bool> read_labels(const fs::path& file) {
  std::map<size_t, bool> labels;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const size_t comma = line.find(',');
    if (comma == std::string::npos || comma + 1 >= line.size() || line[comma + 1] == ',') continue;
    labels[std::stoul(line.substr(0, comma))] = line[comma + 1] == '1';
  }
  return labels;
}

std::string label_agreement(const std::vector<bool>& obstacle,
                            const std::map<size_t, bool>& labels) {
  if (labels.empty()) return "-";
  size_t right = 0;
  for (const auto& [frame, truth] : labels)
    right += frame < obstacle.size() && obstacle[frame] == truth;
  return fmt::format("{:.0f}%",
                     100.0 * static_cast<double>(right) / static_cast<double>(labels.size()));
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path config = argc > 1 ? fs::path(argv[1]) : fs::path("config/ontology.yaml");
  const fs::path data = argc > 2 ? fs::path(argv[2]) : fs::path("/work/shared/data");
  const std::optional<fs::path> plugins =
      argc > 3 ? std::optional<fs::path>(argv[3]) : std::nullopt;
  const int repetitions = argc > 4 ? std::max(1, std::stoi(argv[4])) : 3;
  const fs::path out = fs::temp_directory_path() / "bench_schedules.jsonl";
  // The table goes to stdout; the host's logs to stderr, where they belong.
  spdlog::set_default_logger(spdlog::stderr_color_mt("bench"));

  const std::vector<Clip> clips = clips_in(data);
  if (clips.empty()) {
    std::cerr << "no clips under " << data << "\n";
    return 1;
  }
  const std::vector<monocle::ScheduleKind> schedules = {monocle::ScheduleKind::adaptive,
                                                        monocle::ScheduleKind::all_threads};
  fmt::print(
      "| clip | schedule | CPU ms/frame | agents' CPU ms/frame | fps | full estimations "
      "per agent | obstacle frames | agreement with all-threads | agreement with labels |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|\n");
  for (const Clip& clip : clips) {
    std::map<monocle::ScheduleKind, std::vector<Outcome>> outcomes;
    try {
      for (int rep = 0; rep < repetitions; ++rep) {
        for (const monocle::ScheduleKind schedule : schedules) {  // interleaved: drift hits both
          outcomes[schedule].push_back(run_once(clip, schedule, config, plugins, out));
        }
      }
    } catch (const std::exception& error) {
      std::cerr << clip.name << ": " << error.what() << "\n";
      return 1;
    }
    const std::map<size_t, bool> labels = read_labels(clip.labels);
    const std::vector<bool>& baseline =
        outcomes[monocle::ScheduleKind::all_threads].front().obstacle;
    for (const monocle::ScheduleKind schedule : schedules) {
      const std::vector<Outcome>& reps = outcomes[schedule];
      std::vector<double> cpu;
      std::vector<double> agent_cpu;
      std::vector<double> fps;
      for (const Outcome& o : reps) {
        cpu.push_back(o.cpu_ms_per_frame);
        agent_cpu.push_back(o.agent_ms_per_frame);
        fps.push_back(o.fps);
      }
      const Outcome& first = reps.front();
      std::string runs;
      for (const auto& [id, count] : first.runs) {
        runs += fmt::format("{}{} {}/{}", runs.empty() ? "" : ", ", id, count, first.frames);
      }
      size_t same = 0;
      for (size_t i = 0; i < first.obstacle.size() && i < baseline.size(); ++i) {
        same += first.obstacle[i] == baseline[i];
      }
      // Decisions of one schedule are the same in every repetition (replays
      // are deterministic), so the first repetition stands for all.
      bool repeatable = true;
      for (const Outcome& o : reps) repeatable = repeatable && o.obstacle == first.obstacle;
      fmt::print("| {} | {} | {:.2f} | {:.2f} | {:.0f} | {} | {} | {:.0f}%{} | {} |\n", clip.name,
                 monocle::to_string(schedule), median(cpu), median(agent_cpu), median(fps), runs,
                 std::count(first.obstacle.begin(), first.obstacle.end(), true),
                 100.0 * static_cast<double>(same) /
                     static_cast<double>(std::max<size_t>(baseline.size(), 1)),
                 repeatable ? "" : " (varies between repetitions!)",
                 label_agreement(first.obstacle, labels));
    }
  }
  fs::remove(out);
  return 0;
}
