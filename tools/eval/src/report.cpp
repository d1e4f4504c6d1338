#include "monocle/eval/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace monocle {
namespace {

nlohmann::json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

nlohmann::json metrics_json(const DetectionMetrics& m) {
  return {{"true_positives", m.true_positives},
          {"false_positives", m.false_positives},
          {"true_negatives", m.true_negatives},
          {"false_negatives", m.false_negatives},
          {"unlabelled", m.unlabelled},
          {"precision", optional_json(m.precision)},
          {"recall", optional_json(m.recall)},
          {"f1", optional_json(m.f1)},
          {"false_alarm_rate", optional_json(m.false_alarm_rate)},
          {"detected", m.detected ? nlohmann::json(*m.detected) : nlohmann::json(nullptr)},
          {"ttc_frames", m.ttc_frames},
          {"ttc_median_relative_error", optional_json(m.ttc_median_relative_error)},
          {"distance_frames", m.distance_frames},
          {"distance_median_abs_error_m", optional_json(m.distance_median_abs_error_m)},
          {"distance_median_relative_error", optional_json(m.distance_median_relative_error)},
          {"unknown_frames", m.unknown_frames},
          {"unknown_share", optional_json(m.unknown_share)}};
}

std::string cell(const std::optional<double>& value, const char* format = "{:.2f}") {
  return value ? fmt::format(fmt::runtime(format), *value) : "—";
}

std::string verdict(const std::optional<bool>& detected) {
  if (!detected) return "—";
  return *detected ? "yes" : "no";
}

std::string percent(const std::optional<double>& value) {
  return value ? fmt::format("{:+.1f} %", 100.0 * *value) : "—";
}

// Every clip's metrics under `mode`, pooled.
DetectionMetrics pooled_metrics(const EvalReport& report, const std::string& mode) {
  std::vector<const DetectionMetrics*> clips;
  for (const ClipResult& clip : report.clips) {
    for (const ModeResult& result : clip.modes) {
      if (result.mode.name == mode) clips.push_back(&result.metrics);
    }
  }
  return pool(clips);
}

nlohmann::json calibration_json(const CalibrationMetrics& c) {
  nlohmann::json bins = nlohmann::json::array();
  for (const CalibrationBin& bin : c.bins) {
    bins.push_back(
        {{"count", bin.count},
         {"mean_confidence",
          bin.count > 0 ? nlohmann::json(bin.confidence_sum / static_cast<double>(bin.count))
                        : nlohmann::json(nullptr)},
         {"share_right", bin.count > 0
                             ? nlohmann::json(bin.right_sum / static_cast<double>(bin.count))
                             : nlohmann::json(nullptr)}});
  }
  return {{"samples", c.samples()},
          {"brier", optional_json(c.brier())},
          {"expected_calibration_error", optional_json(c.expected_calibration_error())},
          {"bins", std::move(bins)}};
}

std::string distance_cell(const DetectionMetrics& m) {
  if (!m.distance_median_abs_error_m) return "— (0)";
  return fmt::format("{:.2f} m, {:.0f} % ({})", *m.distance_median_abs_error_m,
                     100.0 * *m.distance_median_relative_error, m.distance_frames);
}

}  // namespace

CalibrationMetrics pooled_calibration(const EvalReport& report, const std::string& mode,
                                      const std::string& agent, bool calibrated) {
  CalibrationMetrics pooled;
  for (const ClipResult& clip : report.clips) {
    for (const ModeResult& result : clip.modes) {
      if (result.mode.name != mode) continue;
      const auto& by_agent = calibrated ? result.calibrated : result.calibration;
      if (const auto it = by_agent.find(agent); it != by_agent.end()) pooled.add(it->second);
    }
  }
  return pooled;
}

CalibrationMetrics pooled_decision_calibration(const EvalReport& report, const std::string& mode) {
  CalibrationMetrics pooled;
  for (const ClipResult& clip : report.clips) {
    for (const ModeResult& result : clip.modes) {
      if (result.mode.name == mode) pooled.add(result.decision_calibration);
    }
  }
  return pooled;
}

OverallSummary summarize(const EvalReport& report) {
  OverallSummary overall;
  for (const EvalMode& mode : report.modes) {
    ModeTally tally;
    tally.mode = mode.name;
    for (const ClipResult& clip : report.clips) {
      for (const ModeResult& result : clip.modes) {
        if (result.mode.name != mode.name) continue;
        if (result.metrics.detected) {
          ++tally.scored;
          tally.detected += *result.metrics.detected ? 1 : 0;
        }
        tally.frames += result.frames;
        tally.cpu_ms += result.cpu_ms_per_frame * static_cast<double>(result.frames);
      }
    }
    overall.modes.push_back(tally);
  }
  std::vector<const ModeTally*> singles;
  for (size_t i = 0; i < report.modes.size(); ++i) {
    const ModeTally& tally = overall.modes[i];
    if (report.modes[i].single_agent()) singles.push_back(&tally);
    const double cpu_per_frame =
        tally.frames > 0 ? tally.cpu_ms / static_cast<double>(tally.frames) : 0.0;
    if (tally.mode == "adaptive") {
      overall.system_detected = tally.detected;
      overall.adaptive_cpu_ms_per_frame = cpu_per_frame;
    }
    if (tally.mode == "all-threads") overall.all_threads_cpu_ms_per_frame = cpu_per_frame;
  }
  if (!singles.empty()) {
    const auto best = std::max_element(
        singles.begin(), singles.end(),
        [](const ModeTally* a, const ModeTally* b) { return a->detected < b->detected; });
    overall.best_single_detected = (*best)->detected;
    overall.best_single_mode = (*best)->mode;
    const int sum =
        std::accumulate(singles.begin(), singles.end(), 0,
                        [](int total, const ModeTally* t) { return total + t->detected; });
    overall.mean_single_detected = static_cast<double>(sum) / static_cast<double>(singles.size());
  }
  if (overall.system_detected && overall.best_single_detected) {
    overall.improvement_over_best_single =
        relative_improvement(*overall.system_detected, *overall.best_single_detected);
    overall.improvement_over_mean_single =
        relative_improvement(*overall.system_detected, *overall.mean_single_detected);
  }
  if (overall.adaptive_cpu_ms_per_frame && overall.all_threads_cpu_ms_per_frame &&
      *overall.all_threads_cpu_ms_per_frame > 0.0) {
    overall.cpu_saving =
        1.0 - *overall.adaptive_cpu_ms_per_frame / *overall.all_threads_cpu_ms_per_frame;
  }
  return overall;
}

nlohmann::json to_json(const EvalReport& report) {
  nlohmann::json json;
  json["manifest"] = report.manifest.string();
  json["config"] = report.config.string();
  json["agents"] = report.agent_ids;
  json["modes"] = nlohmann::json::array();
  for (const EvalMode& mode : report.modes) json["modes"].push_back(mode.name);
  json["definitions"] = {
      {"detected_with_positives", fmt::format("recall >= {} and false_alarm_rate <= {}",
                                              kDetectedMinRecall, kDetectedMaxFalseAlarmRate)},
      {"detected_all_negative", fmt::format("false_alarm_rate <= {}", kDetectedMaxFalseAlarmRate)},
      {"improvement", "(system_detected - single_detected) / single_detected"},
      {"cpu_saving", "1 - adaptive_cpu_ms_per_frame / all_threads_cpu_ms_per_frame"}};
  nlohmann::json clips = nlohmann::json::array();
  for (const ClipResult& clip : report.clips) {
    nlohmann::json entry;
    entry["name"] = clip.clip.name;
    entry["source"] = clip.clip.source.string();
    entry["labelled_frames"] = clip.labelled_frames;
    entry["skipped"] = clip.skipped ? nlohmann::json(*clip.skipped) : nlohmann::json(nullptr);
    if (clip.withheld) {
      entry["withheld"] = {{"modes", clip.withheld_modes}, {"reason", *clip.withheld}};
    }
    entry["pictures"] = nlohmann::json::array();
    for (const auto& picture : clip.pictures) entry["pictures"].push_back(picture.string());
    nlohmann::json modes = nlohmann::json::object();
    for (const ModeResult& result : clip.modes) {
      modes[result.mode.name] = {{"decisions", result.decisions.string()},
                                 {"frames", result.frames},
                                 {"cpu_ms_per_frame", result.cpu_ms_per_frame},
                                 {"agent_cpu_ms_per_frame", result.agent_cpu_ms_per_frame},
                                 {"wall_s", result.wall_s},
                                 {"chosen", result.chosen},
                                 {"metrics", metrics_json(result.metrics)}};
      nlohmann::json calibration = nlohmann::json::object();
      for (const auto& [agent, metrics] : result.calibration) {
        calibration[agent] = calibration_json(metrics);
      }
      modes[result.mode.name]["calibration"] = std::move(calibration);
      nlohmann::json calibrated = nlohmann::json::object();
      for (const auto& [agent, metrics] : result.calibrated) {
        calibrated[agent] = calibration_json(metrics);
      }
      modes[result.mode.name]["calibrated"] = std::move(calibrated);
      modes[result.mode.name]["decision_calibration"] =
          calibration_json(result.decision_calibration);
    }
    entry["modes"] = std::move(modes);
    clips.push_back(std::move(entry));
  }
  json["clips"] = std::move(clips);
  const OverallSummary overall = summarize(report);
  nlohmann::json detected = nlohmann::json::object();
  for (const ModeTally& tally : overall.modes) {
    detected[tally.mode] = {
        {"detected", tally.detected},
        {"scored", tally.scored},
        {"cpu_ms_per_frame",
         tally.frames > 0 ? tally.cpu_ms / static_cast<double>(tally.frames) : 0.0},
        {"pooled", metrics_json(pooled_metrics(report, tally.mode))}};
  }
  json["overall"] = {
      {"modes", detected},
      {"system_detected", overall.system_detected ? nlohmann::json(*overall.system_detected)
                                                  : nlohmann::json(nullptr)},
      {"best_single_mode", overall.best_single_mode ? nlohmann::json(*overall.best_single_mode)
                                                    : nlohmann::json(nullptr)},
      {"best_single_detected", overall.best_single_detected
                                   ? nlohmann::json(*overall.best_single_detected)
                                   : nlohmann::json(nullptr)},
      {"mean_single_detected", optional_json(overall.mean_single_detected)},
      {"improvement_over_best_single", optional_json(overall.improvement_over_best_single)},
      {"improvement_over_mean_single", optional_json(overall.improvement_over_mean_single)},
      {"adaptive_cpu_ms_per_frame", optional_json(overall.adaptive_cpu_ms_per_frame)},
      {"all_threads_cpu_ms_per_frame", optional_json(overall.all_threads_cpu_ms_per_frame)},
      {"cpu_saving", optional_json(overall.cpu_saving)}};
  return json;
}

std::string to_markdown(const EvalReport& report) {
  std::string md = "# Evaluation report\n\n";
  md += fmt::format("Manifest `{}`, ontology `{}`. Definitions: docs/evaluation.md.\n\n",
                    report.manifest.string(), report.config.string());

  md += "## Scenarios detected\n\n";
  md += fmt::format(
      "A clip is detected when recall >= {} and false-alarm rate <= {} (all-negative clip: "
      "false-alarm rate <= {}); cells give detected (recall / false-alarm rate).\n\n",
      kDetectedMinRecall, kDetectedMaxFalseAlarmRate, kDetectedMaxFalseAlarmRate);
  md += "| clip |";
  for (const EvalMode& mode : report.modes) md += " " + mode.name + " |";
  md += "\n|---|";
  for (size_t i = 0; i < report.modes.size(); ++i) md += "---|";
  md += "\n";
  for (const ClipResult& clip : report.clips) {
    md += "| " + clip.clip.name + " |";
    for (const EvalMode& mode : report.modes) {
      const auto result =
          std::find_if(clip.modes.begin(), clip.modes.end(),
                       [&](const ModeResult& r) { return r.mode.name == mode.name; });
      const bool withheld = std::find(clip.withheld_modes.begin(), clip.withheld_modes.end(),
                                      mode.name) != clip.withheld_modes.end();
      if (withheld) {
        md += " withheld (calibrated on it) |";
      } else if (result == clip.modes.end()) {
        md += " skipped |";
      } else if (!result->metrics.detected) {
        md += " unlabelled |";
      } else {
        md += fmt::format(" {} ({} / {}) |", verdict(result->metrics.detected),
                          cell(result->metrics.recall), cell(result->metrics.false_alarm_rate));
      }
    }
    md += "\n";
  }
  const OverallSummary overall = summarize(report);
  md += "| **detected** |";
  for (const ModeTally& tally : overall.modes)
    md += fmt::format(" **{} / {}** |", tally.detected, tally.scored);
  md += "\n\n";

  md += "## Every frame of every clip, pooled\n\n";
  md +=
      "Counts summed over the clips, then the ratios; an unknown decision counts as clear. "
      "Errors are medians over the frames where both the labels and the decision have a "
      "value.\n\n";
  md +=
      "| mode | frames | F1 | precision | recall | false alarms | TTC err (n) | distance err (n) "
      "| unknown |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const EvalMode& mode : report.modes) {
    const DetectionMetrics m = pooled_metrics(report, mode.name);
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} ({}) | {} | {} |\n", mode.name,
                      m.positives() + m.negatives(), cell(m.f1, "{:.3f}"),
                      cell(m.precision, "{:.3f}"), cell(m.recall, "{:.3f}"),
                      cell(m.false_alarm_rate), cell(m.ttc_median_relative_error), m.ttc_frames,
                      distance_cell(m), cell(m.unknown_share));
  }
  md += "\n## Confidence against outcome\n\n";
  md +=
      "Each agent's confidence is meant as the probability that its obstacle answer is right "
      "(docs/agents.md). Over the frames it answered afresh, pooled: the Brier score (mean of "
      "(confidence − right)², 0 is perfect) and the expected calibration error over "
      "10 confidence bins (0 = it means what it says). Under an arbiter that calibrates, "
      "the same of the calibrated probabilities (docs/calibration.md).\n\n";
  md +=
      "| mode | agent | answers | Brier | calibration error | calibrated: Brier | calibrated: "
      "calibration error |\n|---|---|---|---|---|---|---|\n";
  for (const EvalMode& mode : report.modes) {
    for (const std::string& agent : report.agent_ids) {
      if (mode.only && *mode.only != agent) continue;
      const CalibrationMetrics c = pooled_calibration(report, mode.name, agent);
      if (c.samples() == 0) continue;
      const CalibrationMetrics k = pooled_calibration(report, mode.name, agent, true);
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", mode.name, agent, c.samples(),
                        cell(c.brier(), "{:.3f}"), cell(c.expected_calibration_error(), "{:.3f}"),
                        cell(k.brier(), "{:.3f}"), cell(k.expected_calibration_error(), "{:.3f}"));
    }
  }
  md += "\n## The chosen answer\n\n";
  md +=
      "The decision's own confidence against whether the decision was right, over the frames "
      "with a known decision, pooled; and how often each agent's answer was taken (under fused: "
      "the agent that pulled hardest for the answer).\n\n";
  md += "| mode | decisions | Brier | calibration error | chosen |\n|---|---|---|---|---|\n";
  for (const EvalMode& mode : report.modes) {
    const CalibrationMetrics d = pooled_decision_calibration(report, mode.name);
    std::map<std::string, uint64_t> chosen;
    uint64_t frames = 0;
    for (const ClipResult& clip : report.clips) {
      for (const ModeResult& result : clip.modes) {
        if (result.mode.name != mode.name) continue;
        frames += result.frames;
        for (const auto& [agent, count] : result.chosen) chosen[agent] += count;
      }
    }
    std::string shares;
    for (const auto& [agent, count] : chosen) {
      shares += fmt::format(
          "{}{} {:.0f} %", shares.empty() ? "" : ", ", agent,
          frames > 0 ? 100.0 * static_cast<double>(count) / static_cast<double>(frames) : 0.0);
    }
    md += fmt::format("| {} | {} | {} | {} | {} |\n", mode.name, d.samples(),
                      cell(d.brier(), "{:.3f}"), cell(d.expected_calibration_error(), "{:.3f}"),
                      shares);
  }
  md += "\n## Overall\n\n| quantity | value |\n|---|---|\n";
  if (overall.system_detected)
    md += fmt::format("| system (adaptive) scenarios detected | {} |\n", *overall.system_detected);
  if (overall.best_single_detected) {
    md += fmt::format("| best single agent ({}) | {} |\n", *overall.best_single_mode,
                      *overall.best_single_detected);
    md += fmt::format("| mean single agent | {:.2f} |\n", *overall.mean_single_detected);
    md += fmt::format("| improvement over best single = (system − best) / best | {} |\n",
                      percent(overall.improvement_over_best_single));
    md += fmt::format("| improvement over mean single = (system − mean) / mean | {} |\n",
                      percent(overall.improvement_over_mean_single));
  }
  if (overall.adaptive_cpu_ms_per_frame) {
    md += fmt::format("| CPU adaptive, ms/frame | {:.2f} |\n", *overall.adaptive_cpu_ms_per_frame);
  }
  if (overall.all_threads_cpu_ms_per_frame) {
    md += fmt::format("| CPU all-threads, ms/frame | {:.2f} |\n",
                      *overall.all_threads_cpu_ms_per_frame);
  }
  if (overall.cpu_saving) {
    md += fmt::format("| CPU saving = 1 − adaptive / all-threads | {} |\n",
                      percent(overall.cpu_saving));
  }
  md += "\n## Per clip\n\n";
  for (const ClipResult& clip : report.clips) {
    md += "### " + clip.clip.name + "\n\n";
    if (clip.skipped) {
      md += "Skipped: " + *clip.skipped + "\n\n";
      continue;
    }
    if (clip.withheld) {
      md += fmt::format("Not scored under {}: {}.\n\n", fmt::join(clip.withheld_modes, ", "),
                        *clip.withheld);
    }
    if (!clip.labelled)
      md += "No obstacle labels: detection is not scored (TTC is, where labelled).\n\n";
    md +=
        "| mode | frames | TP | FP | TN | FN | precision | recall | F1 | false alarms | detected | "
        "TTC err (n) | distance err (n) | unknown "
        "| CPU ms/frame | agents ms/frame | chosen "
        "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const ModeResult& r : clip.modes) {
      const DetectionMetrics& m = r.metrics;
      std::string chosen;
      for (const auto& [id, frames] : r.chosen)
        chosen += (chosen.empty() ? "" : ", ") + fmt::format("{} {}", id, frames);
      md += fmt::format(
          "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} ({}) | {} | {} | {:.2f} | "
          "{:.2f} | {} |\n",
          r.mode.name, r.frames, m.true_positives, m.false_positives, m.true_negatives,
          m.false_negatives, cell(m.precision), cell(m.recall), cell(m.f1),
          cell(m.false_alarm_rate), verdict(m.detected), cell(m.ttc_median_relative_error),
          m.ttc_frames, distance_cell(m), cell(m.unknown_share), r.cpu_ms_per_frame,
          r.agent_cpu_ms_per_frame, chosen.empty() ? "—" : chosen);
    }
    md += "\n";
    for (const auto& picture : clip.pictures) md += "- " + picture.string() + "\n";
    md += "\n";
  }
  return md;
}

}  // namespace monocle
