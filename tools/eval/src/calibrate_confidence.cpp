#include "monocle/eval/calibrate_confidence.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/decide/arbiter.hpp"
#include "monocle/eval/atomic_file.hpp"
#include "monocle/eval/clip_run.hpp"
#include "monocle/eval/metrics.hpp"
#include "monocle/run/host_setup.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

namespace monocle {
namespace {

// An agent's state on one frame, as the arbiter saw it.
struct SeenAnswer {
  double confidence = 0.0;
  bool obstacle = false;
  bool fresh = false;
  std::optional<double> distance_error;  // relative, against the label's distance
  std::optional<double> ttc_error;
};

std::optional<double> relative_error(const std::optional<double>& value,
                                     const std::optional<double>& truth) {
  if (!value || !truth || !(*truth > 0.0) || !std::isfinite(*truth) || !std::isfinite(*value)) {
    return std::nullopt;
  }
  return std::fabs(*value - *truth) / *truth;
}

std::optional<double> median_if_any(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  return median(values);
}

// Per frame with a label: what each agent (by index) answered, if it took part.
struct SeenFrame {
  std::vector<std::optional<SeenAnswer>> agents;
  bool obstacle = false;
};

void collect(const std::vector<FrameLabel>& labels, const std::vector<FrameTrace>& trace,
             const std::vector<std::string>& agent_ids, std::vector<SeenFrame>& frames) {
  for (const FrameTrace& frame : trace) {
    if (frame.frame >= labels.size() || !labels[frame.frame].obstacle.has_value()) continue;
    SeenFrame seen;
    seen.obstacle = *labels[frame.frame].obstacle;
    for (const std::string& id : agent_ids) {
      const auto it = frame.agents.find(id);
      if (it == frame.agents.end() || !it->second.obstacle.has_value() ||
          it->second.confidence < kLeastEstimateConfidence) {
        seen.agents.emplace_back();
        continue;
      }
      const FrameLabel& label = labels[frame.frame];
      seen.agents.emplace_back(SeenAnswer{it->second.confidence, *it->second.obstacle,
                                          it->second.ran,
                                          relative_error(it->second.distance_m, label.distance_m),
                                          relative_error(it->second.ttc_s, label.ttc_s)});
    }
    frames.push_back(std::move(seen));
  }
}

}  // namespace

CalibrateOutcome calibrate_confidence(const CalibrateOptions& options) {
  EvalManifest manifest = read_manifest(options.manifest);
  if (options.set.has_value()) keep_set(manifest, *options.set);
  const PreparedHost host = prepare_host(HostSetupOptions{
      options.config, options.plugin_paths, std::nullopt, options.log_level_from_command_line});
  const std::vector<std::string>& agent_ids = host.active_ids;

  CalibrateOutcome outcome;
  outcome.calibration.command = options.command;
  std::vector<std::vector<AnswerSample>> answers(agent_ids.size());
  std::vector<std::vector<double>> distance_errors(agent_ids.size());
  std::vector<std::vector<double>> ttc_errors(agent_ids.size());
  std::vector<SeenFrame> frames;
  std::vector<FrameTrace> trace;
  for (size_t c = 0; c < manifest.clips.size(); ++c) {
    const EvalClip& clip = manifest.clips[c];
    if (stop_requested().load()) break;
    if (const std::optional<std::string> missing = missing_input(clip)) {
      spdlog::warn("calibrate: skipping clip '{}': {}", clip.name, *missing);
      outcome.skipped.push_back(clip.name + ": " + *missing);
      continue;
    }
    const ClipTruth truth = read_clip_truth(clip);
    SessionOptions session;
    // The confidences as the agents state them are what is being fitted, on
    // every frame: the adaptive schedule lets calm answers stand, so the
    // fresh answers it gives are a sample skewed towards danger.
    session.arbiter = ArbiterKind::most_confident;
    session.schedule = ScheduleKind::all_threads;
    try {
      spdlog::info("calibrate: {}", clip.name);
      (void)trace_clip(host, clip, truth, session, trace, nullptr);
    } catch (const InputError& failure) {
      spdlog::warn("calibrate: skipping clip '{}': {}", clip.name, failure.what());
      outcome.skipped.push_back(clip.name + ": " + failure.what());
      continue;
    }
    const size_t first = frames.size();
    collect(truth.labels, trace, agent_ids, frames);
    if (frames.size() == first) {
      outcome.skipped.push_back(clip.name + ": no labelled frame");
      continue;
    }
    outcome.calibration.fitted_on.push_back(clip.name);
    for (size_t f = first; f < frames.size(); ++f) {
      for (size_t a = 0; a < agent_ids.size(); ++a) {
        const std::optional<SeenAnswer>& seen = frames[f].agents[a];
        // Carried results repeat an answer: each answer counts once.
        if (!seen || !seen->fresh) continue;
        answers[a].push_back(AnswerSample{seen->confidence, seen->obstacle,
                                          seen->obstacle == frames[f].obstacle, c});
        if (seen->distance_error) distance_errors[a].push_back(*seen->distance_error);
        if (seen->ttc_error) ttc_errors[a].push_back(*seen->ttc_error);
      }
    }
  }
  if (outcome.calibration.fitted_on.empty()) {
    throw InputError({Diagnostic{options.manifest,
                                 {},
                                 "no clip with labels could be run, so there is nothing to fit; "
                                 "make the generated suite with 'build/bin/scenegen --out "
                                 "build/scenarios', or check the manifest's paths"}});
  }

  for (size_t a = 0; a < agent_ids.size(); ++a) {
    AgentFitReport& report = outcome.agents[agent_ids[a]];
    std::optional<AgentCalibration> fitted = fit_agent(answers[a], options.fit, report);
    for (const auto& [candidate, loss] : report.candidates) {
      spdlog::info("calibrate: {}: {} held-out log loss {:.4f}", agent_ids[a], candidate, loss);
    }
    if (!fitted) {
      spdlog::warn(
          "calibrate: agent '{}' gave {} answers on labelled frames, fewer than {}; it "
          "stays uncalibrated",
          agent_ids[a], answers[a].size(), options.fit.least_samples);
      continue;
    }
    fitted->agent_id = agent_ids[a];
    fitted->version = host.catalog.find(agent_ids[a])->schema().version;
    fitted->distance_error = median_if_any(distance_errors[a]);
    fitted->ttc_error = median_if_any(ttc_errors[a]);
    outcome.calibration.agents.push_back(std::move(*fitted));
  }

  // The fused arbiter's weights, on every frame as the arbiter sees it
  // (carried results included), with the maps just fitted.
  std::vector<FusionSample> fusion;
  fusion.reserve(frames.size());
  for (const SeenFrame& frame : frames) {
    FusionSample sample;
    sample.obstacle = frame.obstacle;
    for (size_t a = 0; a < agent_ids.size(); ++a) {
      const std::optional<SeenAnswer>& seen = frame.agents[a];
      if (!seen) {
        sample.log_odds.push_back(0.0);
        continue;
      }
      const AgentCalibration* entry = outcome.calibration.find(agent_ids[a]);
      const double right =
          entry != nullptr
              ? entry->probability_right(seen->obstacle, seen->confidence)
              : std::clamp(seen->confidence, kLeastProbability, 1.0 - kLeastProbability);
      const double p = seen->obstacle ? right : 1.0 - right;
      sample.log_odds.push_back(std::log(p / (1.0 - p)));
    }
    fusion.push_back(std::move(sample));
  }
  const FusionFit fused = fit_fusion(fusion, agent_ids.size());
  outcome.calibration.fused_bias = fused.bias;
  for (size_t a = 0; a < agent_ids.size(); ++a) {
    for (AgentCalibration& entry : outcome.calibration.agents) {
      if (entry.agent_id == agent_ids[a]) entry.fused_weight = fused.weights[a];
    }
  }
  outcome.calibration.file = options.out;
  write_file_atomically(options.out, confidence_calibration_text(outcome.calibration),
                        "calibration");
  return outcome;
}

}  // namespace monocle
