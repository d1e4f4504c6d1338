#include "monocle/eval/clip_run.hpp"

#include "monocle/output/decision_json.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>

namespace monocle {

ClipTruth read_clip_truth(const EvalClip& clip) {
  ClipTruth truth;
  if (clip.labels && std::filesystem::exists(*clip.labels))
    truth.labels = read_labels(*clip.labels);
  if (clip.camera && std::filesystem::exists(*clip.camera)) {
    truth.camera = load_camera_file(*clip.camera);
    if (truth.camera.danger.has_value()) {
      const size_t changed = judge_by_danger_rule(truth.labels, *truth.camera.danger);
      if (changed > 0) {
        spdlog::info("eval: {}: the danger rule of {} changes {} of the labels' obstacle values",
                     clip.name, clip.camera->string(), changed);
      }
    }
  }
  return truth;
}

std::optional<std::string> missing_input(const EvalClip& clip) {
  if (!std::filesystem::exists(clip.source)) {
    return "source " + clip.source.string() + " does not exist";
  }
  if (clip.labels && !std::filesystem::exists(*clip.labels)) {
    return "labels " + clip.labels->string() + " do not exist";
  }
  if (clip.imu && !std::filesystem::exists(*clip.imu)) {
    return "imu " + clip.imu->string() + " does not exist";
  }
  if (clip.camera && !std::filesystem::exists(*clip.camera)) {
    return "camera " + clip.camera->string() + " does not exist";
  }
  return std::nullopt;
}

RunSummary trace_clip(const PreparedHost& host, const EvalClip& clip, const ClipTruth& truth,
                      SessionOptions options, std::vector<FrameTrace>& trace,
                      JsonLinesWriter* decisions) {
  SourceOptions source;
  source.source = clip.source.string();
  source.fps = clip.fps;
  source.imu = clip.imu;
  source.fixed_pitch_deg = clip.pitch_deg;
  // The report's pictures open the clip again, in colour (plots.cpp).
  source.colour = agents_read_colour(host, options.only);
  // The clip's own camera and its labels' danger rule: the system answers
  // the question the labels ask.
  options.camera = truth.camera.camera;
  options.danger = truth.camera.danger;
  Session session(host, open_frame_source(source), options);
  trace.clear();
  while (const FrameRecord* record = session.step()) {
    const nlohmann::json line = to_json(*record);
    if (decisions != nullptr) decisions->write(line);
    trace.push_back(frame_trace_of(line));
  }
  return session.finish();
}

}  // namespace monocle
