#include "monocle/eval/runner.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/base/json_lines_writer.hpp"
#include "monocle/eval/atomic_file.hpp"
#include "monocle/eval/clip_run.hpp"
#include "monocle/eval/labels.hpp"
#include "monocle/eval/plots.hpp"
#include "monocle/eval/report.hpp"
#include "monocle/eval/trace.hpp"
#include "monocle/ontology/ontology_parse.hpp"
#include "monocle/ontology/schedule_names.hpp"
#include "monocle/output/decision_json.hpp"
#include "monocle/run/host_setup.hpp"
#include "monocle/run/session.hpp"
#include "monocle/view/palette.hpp"
#include "monocle/view/picture_files.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <array>

namespace monocle {
namespace {

// File names keep ':' out (it means something to shells and to Windows).
std::string file_stem_of(const EvalMode& mode) {
  return mode.only ? "only-" + *mode.only : mode.name;
}

void write_reports(const EvalOptions& options, const EvalReport& report) {
  write_file_atomically(options.out_dir / "report.json", to_json(report).dump(2) + "\n", "report");
  write_file_atomically(options.out_dir / "report.md", to_markdown(report), "report");
}

// One mode on one clip: a session on the prepared host, its decisions written
// as JSON lines (for the reader of the report) and scored in memory.
ModeResult run_mode(const EvalOptions& options, const PreparedHost& host, const EvalClip& clip,
                    const ClipTruth& truth, const EvalMode& mode, std::vector<FrameTrace>& trace) {
  ModeResult result;
  result.mode = mode;
  result.decisions = clip.name + "." + file_stem_of(mode) + ".jsonl";
  SessionOptions session_options;
  session_options.only = mode.only;
  session_options.schedule = mode.schedule;
  session_options.arbiter = mode.arbiter;
  session_options.learned_state = options.learned_state;
  JsonLinesWriter decisions((options.out_dir / result.decisions).string());
  const RunSummary summary = trace_clip(host, clip, truth, session_options, trace, &decisions);
  const std::vector<FrameLabel>& labels = truth.labels;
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
  const std::vector<std::string> ran =
      mode.only ? std::vector<std::string>{*mode.only} : host.active_ids;
  for (const std::string& id : ran) {
    result.calibration[id] = calibration_of(labels, trace, id);
    CalibrationMetrics calibrated = calibration_of(labels, trace, id, true);
    if (calibrated.samples() > 0) result.calibrated[id] = calibrated;
  }
  result.decision_calibration = decision_calibration_of(labels, trace);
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
  write_picture(
      options.out_dir / plot,
      draw_confidence_plot(clip.clip.name + " (" + shown.mode.name + ")", trace, labels, agent_ids),
      png);
  clip.pictures.push_back(plot);
  SourceOptions source;
  source.source = clip.clip.source.string();
  source.fps = clip.clip.fps;
  const std::filesystem::path sheet = clip.clip.name + ".contact.jpg";
  // JPEG: a grid of camera frames is photographic and ten times smaller so.
  write_picture(options.out_dir / sheet, draw_contact_sheet(source, trace, labels, agent_ids),
                {cv::IMWRITE_JPEG_QUALITY, 85});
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
    write_picture(
        options.out_dir / ("reliability." + agent + ".png"),
        draw_reliability_diagram(agent + " (" + shown.name + ")", pooled, agent_colour(i)),
        {cv::IMWRITE_PNG_COMPRESSION, 9});
  }
  // And of the calibrated probabilities, from the first mode that has them.
  for (size_t i = 0; i < report.agent_ids.size(); ++i) {
    const std::string& agent = report.agent_ids[i];
    for (const EvalMode& mode : report.modes) {
      const CalibrationMetrics calibrated = pooled_calibration(report, mode.name, agent, true);
      if (calibrated.samples() == 0) continue;
      write_picture(options.out_dir / ("reliability." + agent + ".calibrated.png"),
                    draw_reliability_diagram(agent + ", calibrated", calibrated, agent_colour(i)),
                    {cv::IMWRITE_PNG_COMPRESSION, 9});
      break;
    }
  }
}

// Whether `mode` decides with the ontology's confidence calibration.
bool decides_calibrated(const Ontology& ontology, const EvalMode& mode) {
  return ontology.calibration.has_value() &&
         mode.arbiter.value_or(ontology.host.arbiter) != ArbiterKind::most_confident;
}

// Why the modes that decide with the calibration must not score `clip`: the
// calibration was fitted on it. Empty when they may.
std::optional<std::string> fitted_on_it(const Ontology& ontology, const EvalClip& clip) {
  if (!ontology.calibration.has_value()) return std::nullopt;
  const std::vector<std::string>& fitted_on = ontology.calibration->fitted_on;
  if (std::find(fitted_on.begin(), fitted_on.end(), clip.name) == fitted_on.end()) {
    return std::nullopt;
  }
  return "the calibration " + ontology.calibration->file.string() +
         " was fitted on this clip, so scoring it with that calibration would flatter the "
         "result; score clips it was not fitted on (--set), or fit one without it "
         "(monocle calibrate-confidence --set)";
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
    if (const std::optional<ScheduleKind> schedule = schedule_from_name(word)) {
      add(EvalMode{word, *schedule, std::nullopt, std::nullopt});
    } else if (word == "single") {
      for (const std::string& id : agent_ids)
        add(EvalMode{"only:" + id, ScheduleKind::adaptive, id, ArbiterKind::most_confident});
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
      add(EvalMode{word, ScheduleKind::adaptive, id, ArbiterKind::most_confident});
    } else if (word.rfind("arbiter:", 0) == 0) {
      const std::string name = word.substr(8);
      const std::array<ArbiterKind, 3> kinds{ArbiterKind::most_confident, ArbiterKind::calibrated,
                                             ArbiterKind::fused};
      const auto* const kind = std::find_if(kinds.begin(), kinds.end(),
                                            [&](ArbiterKind k) { return name == arbiter_name(k); });
      if (kind == kinds.end()) {
        throw InputError({Diagnostic{"--modes",
                                     {},
                                     "'" + word +
                                         "': unknown arbiter; use arbiter:most_confident, "
                                         "arbiter:calibrated or arbiter:fused"}});
      }
      add(EvalMode{word, ScheduleKind::adaptive, std::nullopt, *kind});
    } else {
      throw InputError(
          {Diagnostic{"--modes",
                      {},
                      "unknown mode '" + word +
                          "'; use adaptive, all-threads, sequential, single, only:<agent id> or "
                          "arbiter:<name>"}});
    }
  }
  if (modes.empty()) throw InputError({Diagnostic{"--modes", {}, "no mode to run"}});
  return modes;
}

EvalReport run_evaluation(const EvalOptions& options) {
  EvalReport report;
  report.manifest = options.manifest;
  report.config = options.config;
  EvalManifest manifest = read_manifest(options.manifest);
  if (options.set.has_value()) keep_set(manifest, *options.set);
  // Validates the ontology and plugins once, before any clip runs.
  const PreparedHost host = prepare_host(HostSetupOptions{
      options.config, options.plugin_paths, std::nullopt, options.log_level_from_command_line});
  report.agent_ids = host.active_ids;
  report.modes = expand_modes(options.modes, report.agent_ids);
  // Labels are read up front too: a malformed labels file is bad input, not
  // something to discover after an hour of runs.
  // So are the camera sidecars; a clip's labels are judged by its danger rule.
  std::vector<ClipTruth> truths;
  truths.reserve(manifest.clips.size());
  for (const EvalClip& clip : manifest.clips) truths.push_back(read_clip_truth(clip));
  std::error_code error;
  std::filesystem::create_directories(options.out_dir, error);
  if (error) {
    throw InputError(
        {Diagnostic{options.out_dir, {}, "cannot create the output folder: " + error.message()}});
  }
  for (size_t i = 0; i < manifest.clips.size(); ++i) {
    ClipResult clip;
    clip.clip = manifest.clips[i];
    for (const FrameLabel& label : truths[i].labels)
      clip.labelled_frames += label.obstacle.has_value() ? 1 : 0;
    clip.labelled = clip.labelled_frames > 0;
    clip.skipped = missing_input(clip.clip);
    std::vector<const EvalMode*> to_run;
    if (!clip.skipped) {
      const std::optional<std::string> fitted = fitted_on_it(host.ontology, clip.clip);
      for (const EvalMode& mode : report.modes) {
        if (fitted && decides_calibrated(host.ontology, mode)) {
          clip.withheld_modes.push_back(mode.name);
        } else {
          to_run.push_back(&mode);
        }
      }
      if (fitted && !clip.withheld_modes.empty()) clip.withheld = fitted;
      if (to_run.empty()) clip.skipped = fitted;
    }
    if (clip.skipped) {
      spdlog::warn("eval: skipping clip '{}': {}", clip.clip.name, *clip.skipped);
    } else {
      try {
        std::vector<std::vector<FrameTrace>> traces;  // one per mode run, in memory
        if (clip.withheld) {
          spdlog::warn("eval: clip '{}': not scored under {}: {}", clip.clip.name,
                       fmt::join(clip.withheld_modes, ", "), *clip.withheld);
        }
        for (const EvalMode* mode : to_run) {
          if (stop_requested().load()) break;
          spdlog::info("eval: {} / {}", clip.clip.name, mode->name);
          clip.modes.push_back(
              run_mode(options, host, clip.clip, truths[i], *mode, traces.emplace_back()));
        }
        if (options.pictures)
          draw_pictures(options, report.agent_ids, clip, truths[i].labels, traces);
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
