#include "monocle/eval/runner.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/base/json_lines_writer.hpp"
#include "monocle/eval/labels.hpp"
#include "monocle/eval/plots.hpp"
#include "monocle/eval/report.hpp"
#include "monocle/eval/trace.hpp"
#include "monocle/ontology/ontology_parse.hpp"
#include "monocle/output/decision_json.hpp"
#include "monocle/run/host_setup.hpp"
#include "monocle/run/session.hpp"
#include "monocle/view/palette.hpp"

#include <spdlog/spdlog.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <fstream>

namespace monocle {
namespace {

// File names keep ':' out (it means something to shells and to Windows).
std::string file_stem_of(const EvalMode& mode) {
  return mode.only ? "only-" + *mode.only : mode.name;
}

void write_file(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path partial = file.string() + ".partial";
  {
    std::ofstream out(partial);
    if (!out)
      throw InputError(
          {Diagnostic{file, {}, "cannot write here; check that the folder is writable"}});
    out << text;
  }
  // Renamed into place so a reader never sees half a report.
  std::filesystem::rename(partial, file);
}

void write_reports(const EvalOptions& options, const EvalReport& report) {
  write_file(options.out_dir / "report.json", to_json(report).dump(2) + "\n");
  write_file(options.out_dir / "report.md", to_markdown(report));
}

// One mode on one clip: a session on the prepared host, its decisions written
// as JSON lines (for the reader of the report) and scored in memory.
ModeResult run_mode(const EvalOptions& options, const PreparedHost& host, const EvalClip& clip,
                    const CameraFile& camera, const EvalMode& mode,
                    const std::vector<FrameLabel>& labels, std::vector<FrameTrace>& trace) {
  ModeResult result;
  result.mode = mode;
  result.decisions = clip.name + "." + file_stem_of(mode) + ".jsonl";
  SourceOptions source;
  source.source = clip.source.string();
  source.fps = clip.fps;
  source.imu = clip.imu;
  source.fixed_pitch_deg = clip.pitch_deg;
  SessionOptions session_options;
  session_options.only = mode.only;
  session_options.schedule = mode.schedule;
  // The clip's own camera and its labels' danger rule: the system answers
  // the question the labels ask.
  session_options.camera = camera.camera;
  session_options.danger = camera.danger;
  session_options.learned_state = options.learned_state;

  std::unique_ptr<FrameSource> frames = open_frame_source(source);
  JsonLinesWriter decisions((options.out_dir / result.decisions).string());
  Session session(host, std::move(frames), session_options);
  trace.clear();
  while (const FrameRecord* record = session.step()) {
    const nlohmann::json line = to_json(*record);
    decisions.write(line);
    trace.push_back(frame_trace_of(line));
  }
  const RunSummary summary = session.finish();
  result.frames = summary.frames;
  result.wall_s = summary.wall_s;
  if (summary.frames > 0) {
    const auto frame_count = static_cast<double>(summary.frames);
    result.cpu_ms_per_frame = summary.cpu_s * 1000.0 / frame_count;
    double agent_ms = 0.0;
    for (const AgentRunStats& agent : summary.agents)
      agent_ms += agent.confidence_cpu_ms + agent.process_cpu_ms;
    result.agent_cpu_ms_per_frame = agent_ms / frame_count;
  }
  for (const FrameTrace& frame : trace) {
    if (frame.agent) ++result.chosen[*frame.agent];
  }
  result.metrics = score_clip(labels, outcomes_of(trace));
  for (const std::string& id : session.agent_ids()) {
    result.calibration[id] = calibration_of(labels, trace, id);
  }
  return result;
}

void draw_pictures(const EvalOptions& options, const std::vector<std::string>& agent_ids,
                   ClipResult& clip, const std::vector<FrameLabel>& labels,
                   const std::vector<std::vector<FrameTrace>>& traces) {
  if (clip.modes.empty()) return;
  // The system's run when there is one: its confidences are what the arbiter saw.
  const auto system = std::find_if(clip.modes.begin(), clip.modes.end(),
                                   [](const ModeResult& m) { return m.mode.name == "adaptive"; });
  const size_t shown_index =
      system != clip.modes.end() ? static_cast<size_t>(system - clip.modes.begin()) : 0;
  const ModeResult& shown = clip.modes[shown_index];
  const std::vector<FrameTrace>& trace = traces[shown_index];
  const std::vector<int> png{cv::IMWRITE_PNG_COMPRESSION, 9};
  const std::filesystem::path plot = clip.clip.name + ".confidence.png";
  cv::imwrite(
      (options.out_dir / plot).string(),
      draw_confidence_plot(clip.clip.name + " (" + shown.mode.name + ")", trace, labels, agent_ids),
      png);
  clip.pictures.push_back(plot);
  SourceOptions source;
  source.source = clip.clip.source.string();
  source.fps = clip.clip.fps;
  const std::filesystem::path sheet = clip.clip.name + ".contact.jpg";
  // JPEG: a grid of camera frames is photographic and ten times smaller so.
  cv::imwrite((options.out_dir / sheet).string(),
              draw_contact_sheet(source, trace, labels, agent_ids), {cv::IMWRITE_JPEG_QUALITY, 85});
  clip.pictures.push_back(sheet);
}

// One diagram per agent, its answers pooled over every clip of the system's
// run (adaptive, else the first mode run), beside the report.
void draw_reliability_diagrams(const EvalOptions& options, const EvalReport& report) {
  if (report.modes.empty()) return;
  const auto adaptive = std::find_if(report.modes.begin(), report.modes.end(),
                                     [](const EvalMode& m) { return m.name == "adaptive"; });
  const EvalMode& shown = adaptive != report.modes.end() ? *adaptive : report.modes.front();
  for (size_t i = 0; i < report.agent_ids.size(); ++i) {
    const std::string& agent = report.agent_ids[i];
    const CalibrationMetrics pooled = pooled_calibration(report, shown.name, agent);
    if (pooled.samples() == 0) continue;
    cv::imwrite((options.out_dir / ("reliability." + agent + ".png")).string(),
                draw_reliability_diagram(agent + " (" + shown.name + ")", pooled, agent_colour(i)),
                {cv::IMWRITE_PNG_COMPRESSION, 9});
  }
}

}  // namespace

std::vector<EvalMode> expand_modes(const std::vector<std::string>& words,
                                   const std::vector<std::string>& agent_ids) {
  std::vector<EvalMode> modes;
  const auto add = [&](EvalMode mode) {
    const bool known = std::any_of(modes.begin(), modes.end(),
                                   [&](const EvalMode& m) { return m.name == mode.name; });
    if (!known) modes.push_back(std::move(mode));
  };
  for (const std::string& word : words) {
    if (word == "adaptive") {
      add(EvalMode{"adaptive", ScheduleKind::adaptive, std::nullopt});
    } else if (word == "all-threads") {
      add(EvalMode{"all-threads", ScheduleKind::all_threads, std::nullopt});
    } else if (word == "single") {
      for (const std::string& id : agent_ids)
        add(EvalMode{"only:" + id, ScheduleKind::adaptive, id});
    } else if (word.rfind("only:", 0) == 0) {
      const std::string id = word.substr(5);
      if (std::find(agent_ids.begin(), agent_ids.end(), id) == agent_ids.end()) {
        std::string message = "'";
        message += word;
        message += "': no active agent '";
        message += id;
        message += "' in the ontology";
        throw InputError({Diagnostic{"--modes", {}, message}});
      }
      add(EvalMode{word, ScheduleKind::adaptive, id});
    } else {
      throw InputError({Diagnostic{
          "--modes",
          {},
          "unknown mode '" + word + "'; use adaptive, all-threads, single or only:<agent id>"}});
    }
  }
  if (modes.empty()) throw InputError({Diagnostic{"--modes", {}, "no mode to run"}});
  return modes;
}

EvalReport run_evaluation(const EvalOptions& options) {
  EvalReport report;
  report.manifest = options.manifest;
  report.config = options.config;
  const EvalManifest manifest = read_manifest(options.manifest);
  // Validates the ontology and plugins once, before any clip runs.
  const PreparedHost host = prepare_host(HostSetupOptions{
      options.config, options.plugin_path, std::nullopt, options.log_level_from_command_line});
  report.agent_ids = host.active_ids;
  report.modes = expand_modes(options.modes, report.agent_ids);
  // Labels are read up front too: a malformed labels file is bad input, not
  // something to discover after an hour of runs.
  // So are the camera sidecars; a clip's labels are judged by its danger rule.
  std::vector<std::vector<FrameLabel>> labels(manifest.clips.size());
  std::vector<CameraFile> cameras(manifest.clips.size());
  for (size_t i = 0; i < manifest.clips.size(); ++i) {
    const EvalClip& clip = manifest.clips[i];
    if (clip.labels && std::filesystem::exists(*clip.labels)) labels[i] = read_labels(*clip.labels);
    if (clip.camera && std::filesystem::exists(*clip.camera)) {
      cameras[i] = load_camera_file(*clip.camera);
      if (cameras[i].danger.has_value()) {
        const size_t changed = judge_by_danger_rule(labels[i], *cameras[i].danger);
        if (changed > 0) {
          spdlog::info("eval: {}: the danger rule of {} changes {} of the labels' obstacle values",
                       clip.name, clip.camera->string(), changed);
        }
      }
    }
  }
  std::error_code error;
  std::filesystem::create_directories(options.out_dir, error);
  if (error) {
    throw InputError(
        {Diagnostic{options.out_dir, {}, "cannot create the output folder: " + error.message()}});
  }
  for (size_t i = 0; i < manifest.clips.size(); ++i) {
    ClipResult clip;
    clip.clip = manifest.clips[i];
    for (const FrameLabel& label : labels[i])
      clip.labelled_frames += label.obstacle.has_value() ? 1 : 0;
    clip.labelled = clip.labelled_frames > 0;
    if (!std::filesystem::exists(clip.clip.source)) {
      clip.skipped = "source " + clip.clip.source.string() + " does not exist";
    } else if (clip.clip.labels && !std::filesystem::exists(*clip.clip.labels)) {
      clip.skipped = "labels " + clip.clip.labels->string() + " do not exist";
    } else if (clip.clip.imu && !std::filesystem::exists(*clip.clip.imu)) {
      clip.skipped = "imu " + clip.clip.imu->string() + " does not exist";
    } else if (clip.clip.camera && !std::filesystem::exists(*clip.clip.camera)) {
      clip.skipped = "camera " + clip.clip.camera->string() + " does not exist";
    }
    if (clip.skipped) {
      spdlog::warn("eval: skipping clip '{}': {}", clip.clip.name, *clip.skipped);
    } else {
      try {
        std::vector<std::vector<FrameTrace>> traces;  // one per mode run, in memory
        for (const EvalMode& mode : report.modes) {
          if (stop_requested().load()) break;
          spdlog::info("eval: {} / {}", clip.clip.name, mode.name);
          clip.modes.push_back(run_mode(options, host, clip.clip, cameras[i], mode, labels[i],
                                        traces.emplace_back()));
        }
        if (options.pictures) draw_pictures(options, report.agent_ids, clip, labels[i], traces);
      } catch (const InputError& failure) {
        // A source that exists but does not decode: note it, go on with the others.
        clip.skipped = failure.what();
        clip.modes.clear();
        spdlog::warn("eval: skipping clip '{}': {}", clip.clip.name, *clip.skipped);
      }
    }
    report.clips.push_back(std::move(clip));
    write_reports(options, report);
    if (stop_requested().load()) {
      spdlog::warn("eval: interrupted; the report holds the clips finished so far");
      break;
    }
  }
  if (options.pictures) draw_reliability_diagrams(options, report);
  return report;
}

}  // namespace monocle
