// Issue 14's "Measure" table in one run: on the bundled clip, the shared
// clips and a handful of generated ones, each re-encoded at 320x240, 640x480
// and 1280x720 (MJPG .avi, so decoding stays in the measured path), the
// whole process's CPU per frame under the adaptive, all-threads and
// sequential schedules, adaptive's frames per second with one worker thread
// on one core, and how many of adaptive's decisions are the all-threads
// ones. Every run is the real session (source, agents, arbiter) as
// `monocle eval` runs it; repetitions are interleaved and their medians
// reported. Prints markdown: the table, a row of totals per size, the
// targets of docs/performance.md and whether each is met.
//
//   bench_measure [--quick] [--repetitions N] [--sizes WxH,...] [--clips NAME,...]
//                 [--max-frames N] [--root DIR] [--config FILE] [--plugin-path DIR]
//                 [--keep DIR]
//
// Run from the source root (or give --root): clips come from eval/sample.yaml,
// eval/shared.yaml, eval/drone-corridor.yaml and eval/generated-report.yaml
// (render those first: build/bin/scenegen --out build/scenarios).
// Each clip is centre-cropped to the size's aspect ratio, then scaled (square
// pixels, as a camera of that size would see); a clip with a camera file runs
// with it adjusted to the crop (CLIP.WxH.camera.yaml: a horizontal crop
// narrows the field of view).
// --keep DIR writes the re-encoded clips and their cameras to DIR and leaves
// them there (CLIP.WxH.avi, CLIP.WxH.camera.yaml), so `monocle run` can
// replay one frame by frame (docs/performance.md, "F1 at 1280x720").
#include "bench_stats.hpp"
#include "one_core.hpp"

#include <monocle/base/diagnostics.hpp>
#include <monocle/eval/clip_run.hpp>
#include <monocle/eval/manifest.hpp>
#include <monocle/eval/metrics.hpp>
#include <monocle/eval/trace.hpp>
#include <monocle/hardware/frame_source.hpp>
#include <monocle/ontology/ontology_parse.hpp>
#include <monocle/output/run_summary.hpp>
#include <monocle/run/host_setup.hpp>
#include <monocle/run/session.hpp>
#include <monocle/schedule/scheduler_factory.hpp>

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using monocle::ScheduleKind;

// The targets (docs/performance.md).
constexpr double kCpuRatioTarget = 0.35;
constexpr double kIdenticalTarget = 0.995;
constexpr double kFpsTarget = 300.0;
constexpr std::array<ScheduleKind, 3> kSchedules{ScheduleKind::adaptive, ScheduleKind::all_threads,
                                                 ScheduleKind::sequential};

struct FrameSize {
  int width = 0;
  int height = 0;
  [[nodiscard]] std::string name() const { return fmt::format("{}x{}", width, height); }
};

struct Args {
  int repetitions = 3;
  std::vector<FrameSize> sizes{{320, 240}, {640, 480}, {1280, 720}};
  std::optional<std::set<std::string>> clips;  // by manifest name; all by default
  std::optional<uint64_t> max_frames;
  fs::path root = ".";
  std::optional<fs::path> config;
  std::optional<fs::path> plugins;
  std::optional<fs::path> keep;  // where the re-encoded clips stay; a temporary folder otherwise
};

// The clips of the benchmark, by manifest and name: all of the first three
// manifests' that are picked, and a handful of the generated report suite
// (one of each kind: wall approach, floor object from above, free corridor,
// vegetation), so the whole run stays within minutes on two loaded cores.
struct Pick {
  const char* manifest;
  std::vector<std::string> names;  // empty: every clip of the manifest
};
const std::vector<Pick>& picks() {
  static const std::vector<Pick> kPicks{
      {"eval/sample.yaml", {}},
      {"eval/shared.yaml", {}},
      {"eval/drone-corridor.yaml", {"drone_corridor_01"}},
      {"eval/generated-report.yaml",
       {"plain_wall_approach-s3", "floor_object_from_above-s3", "free_corridor-s3",
        "foliage_near-s3"}},
  };
  return kPicks;
}

[[noreturn]] void usage_error(const std::string& message) {
  std::cerr << "bench_measure: " << message
            << "\nusage: bench_measure [--quick] [--repetitions N] [--sizes WxH,...] "
               "[--clips NAME,...] [--max-frames N] [--root DIR] [--config FILE] "
               "[--plugin-path DIR] [--keep DIR]\n";
  std::exit(2);
}

int positive(const std::string& flag, const std::string& text) {
  try {
    size_t used = 0;
    const int value = std::stoi(text, &used);
    if (used == text.size() && value > 0) return value;
  } catch (const std::exception&) {
  }
  usage_error(flag + " '" + text + "': give a whole number above 0");
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> words;
  std::stringstream in(text);
  std::string word;
  while (std::getline(in, word, ',')) {
    if (!word.empty()) words.push_back(word);
  }
  return words;
}

FrameSize parse_size(const std::string& text) {
  const size_t x = text.find('x');
  if (x == std::string::npos)
    usage_error("--sizes '" + text + "': give WIDTHxHEIGHT, e.g. 640x480");
  return {positive("--sizes", text.substr(0, x)), positive("--sizes", text.substr(x + 1))};
}

Args parse_args(int argc, char** argv) {
  Args args;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage_error(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--quick") {
      // A smoke run: the bundled clip, the smallest size, 30 frames, once.
      args.repetitions = 1;
      args.sizes = {{320, 240}};
      args.clips = std::set<std::string>{"sample"};
      args.max_frames = 30;
    } else if (arg == "--repetitions") {
      args.repetitions = positive(arg, value());
    } else if (arg == "--sizes") {
      args.sizes.clear();
      for (const std::string& word : split(value())) args.sizes.push_back(parse_size(word));
      if (args.sizes.empty()) usage_error("--sizes: give at least one size");
    } else if (arg == "--clips") {
      const std::vector<std::string> names = split(value());
      args.clips = std::set<std::string>(names.begin(), names.end());
    } else if (arg == "--max-frames") {
      args.max_frames = positive(arg, value());
    } else if (arg == "--root") {
      args.root = value();
    } else if (arg == "--config") {
      args.config = fs::path(value());
    } else if (arg == "--plugin-path") {
      args.plugins = fs::path(value());
    } else if (arg == "--keep") {
      args.keep = fs::path(value());
    } else if (arg == "--help" || arg == "-h") {
      usage_error("runs the issue-14 benchmark");
    } else {
      usage_error("unknown argument '" + arg + "'");
    }
  }
  return args;
}

std::vector<monocle::EvalClip> benchmark_clips(const Args& args) {
  std::vector<monocle::EvalClip> clips;
  for (const Pick& pick : picks()) {
    const fs::path file = args.root / pick.manifest;
    const monocle::EvalManifest manifest = monocle::read_manifest(file);
    for (const monocle::EvalClip& clip : manifest.clips) {
      const bool picked = pick.names.empty() || std::find(pick.names.begin(), pick.names.end(),
                                                          clip.name) != pick.names.end();
      if (!picked || (args.clips && args.clips->count(clip.name) == 0)) continue;
      if (const auto missing = monocle::missing_input(clip)) {
        const bool generated = std::string(pick.manifest) == "eval/generated-report.yaml";
        std::cerr << "bench_measure: " << clip.name << " left out: " << *missing
                  << (generated ? " (render it: build/bin/scenegen --out build/scenarios --only " +
                                      clip.name + ")"
                                : std::string())
                  << "\n";
        continue;
      }
      clips.push_back(clip);
    }
  }
  return clips;
}

// The centre of a `source`-sized frame with `target`'s aspect ratio: what a
// camera of that aspect ratio would see, so scaling it to `target` keeps the
// pixels square (the cameras are described by a horizontal field of view with
// square pixels; a stretch would make floor distances and vertical angles
// wrong, docs/performance.md "F1 at 1280x720").
cv::Rect centre_crop(const cv::Size& source, const FrameSize& target) {
  // source.width / source.height against target.width / target.height, in
  // integers so an equal aspect ratio is never cropped by a rounding.
  const int64_t source_wide = static_cast<int64_t>(source.width) * target.height;
  const int64_t target_wide = static_cast<int64_t>(target.width) * source.height;
  if (source_wide > target_wide) {
    const int width =
        std::clamp(static_cast<int>(std::lround(static_cast<double>(target_wide) / target.height)),
                   1, source.width);
    return {(source.width - width) / 2, 0, width, source.height};
  }
  const int height =
      std::clamp(static_cast<int>(std::lround(static_cast<double>(source_wide) / target.width)), 1,
                 source.height);
  return {0, (source.height - height) / 2, source.width, height};
}

// `camera` as seen through `crop` of a `source`-sized frame scaled to
// `target`. A field of view narrows with a horizontal crop (hfov' =
// 2 atan(tan(hfov / 2) crop / source)); intrinsics in source pixels (brought
// there first when calibrated at another size) move to the crop's corner and
// scale with it. A vertical crop keeps the field of view.
monocle::CameraSettings cropped_camera(const monocle::CameraSettings& given, const cv::Size& source,
                                       const cv::Rect& crop, const FrameSize& target) {
  monocle::CameraSettings camera = monocle::intrinsics_at_size(given, source.width, source.height);
  if (camera.fx.has_value()) {
    const double scale_x = static_cast<double>(target.width) / crop.width;
    const double scale_y = static_cast<double>(target.height) / crop.height;
    camera.cx = (camera.cx.value_or(0.5 * source.width) - crop.x) * scale_x;
    camera.cy = (camera.cy.value_or(0.5 * source.height) - crop.y) * scale_y;
    camera.fy = camera.fy.value_or(*camera.fx) * scale_y;
    camera.fx = *camera.fx * scale_x;
  } else if (crop.width < source.width) {
    // camera_for's default when a camera gives neither.
    const double half_rad = camera.hfov_deg.value_or(60.0) * std::numbers::pi / 360.0;
    const double narrowed = std::atan(std::tan(half_rad) * crop.width / source.width);
    camera.hfov_deg = narrowed * 360.0 / std::numbers::pi;
  }
  return camera;
}

// A camera file `load_camera_file` reads back as `file`, every value written
// out (the danger rule's defaults are not the file's to guess).
void write_camera_file(const monocle::CameraFile& file, const fs::path& out,
                       const std::string& from) {
  std::ofstream yaml(out);
  yaml << "# " << from << ", adjusted by bench_measure to its centre crop (square pixels)\n";
  if (file.camera) {
    const monocle::CameraSettings& c = *file.camera;
    yaml << fmt::format("camera:\n  height_m: {}\n", c.height_m);
    if (c.fx) {
      yaml << fmt::format("  fx: {}\n  fy: {}\n  cx: {}\n  cy: {}\n", *c.fx, *c.fy, *c.cx, *c.cy);
    } else {
      yaml << fmt::format("  hfov_deg: {}\n", *c.hfov_deg);
    }
    yaml << fmt::format("  k1: {}\n  k2: {}\n", c.k1, c.k2);
    if (c.pitch_deg)
      yaml << fmt::format("  pitch_deg: {}\n  roll_deg: {}\n", *c.pitch_deg, c.roll_deg);
  }
  if (file.danger) {
    yaml << fmt::format("danger:\n  distance_m: {}\n  ttc_s: {}\n", file.danger->distance_m,
                        file.danger->ttc_s);
  }
  if (!yaml) throw std::runtime_error("cannot write " + out.string());
}

// A clip at one size: the video, and the camera it runs with adjusted to the
// crop when it has one.
struct Reencoded {
  fs::path video;
  std::optional<fs::path> camera;
};

// `clip` decoded by the host's own source, centre-cropped to `size`'s aspect
// ratio and written at `size` as MJPG: every clip then costs the same decode
// at the same size, and is seen as by a camera of that size. `ontology_camera`
// is the camera of a clip without a camera file (the ontology's), adjusted
// alike.
Reencoded reencode(const monocle::EvalClip& clip, const FrameSize& size, const fs::path& folder,
                   const std::optional<monocle::CameraSettings>& ontology_camera) {
  monocle::SourceOptions options;
  options.source = clip.source.string();
  options.fps = clip.fps;
  const std::unique_ptr<monocle::FrameSource> source = monocle::open_frame_source(options);
  const double fps = source->nominal_fps() > 0.0 ? source->nominal_fps() : 30.0;
  Reencoded reencoded;
  reencoded.video = folder / (clip.name + "." + size.name() + ".avi");
  cv::VideoWriter writer(reencoded.video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps,
                         cv::Size(size.width, size.height), true);
  if (!writer.isOpened()) throw std::runtime_error("cannot write " + reencoded.video.string());
  monocle::CapturedFrame frame;
  cv::Mat scaled;
  cv::Mat colour;
  std::optional<std::pair<cv::Size, cv::Rect>> first_crop;  // what the camera is adjusted to
  while (source->next(frame)) {
    const cv::Rect crop = centre_crop(frame.image.size(), size);
    if (!first_crop) first_crop.emplace(frame.image.size(), crop);
    const bool smaller = size.width < crop.width;
    cv::resize(frame.image(crop), scaled, cv::Size(size.width, size.height), 0, 0,
               smaller ? cv::INTER_AREA : cv::INTER_LINEAR);
    if (scaled.channels() == 1) {
      cv::cvtColor(scaled, colour, cv::COLOR_GRAY2BGR);
      writer.write(colour);
    } else {
      writer.write(scaled);
    }
  }
  if (first_crop && (clip.camera || ontology_camera)) {
    // Without a camera file the danger rule stays the ontology's: the file
    // written has no danger section then.
    monocle::CameraFile camera;
    if (clip.camera) {
      camera = monocle::load_camera_file(*clip.camera);
    } else {
      camera.camera = ontology_camera;
    }
    if (camera.camera) {
      camera.camera = cropped_camera(*camera.camera, first_crop->first, first_crop->second, size);
    }
    reencoded.camera = folder / (clip.name + "." + size.name() + ".camera.yaml");
    write_camera_file(camera, *reencoded.camera,
                      clip.camera ? clip.camera->string() : "the ontology's camera");
  }
  return reencoded;
}

struct Run {
  uint64_t frames = 0;
  double cpu_s = 0.0;
  double wall_s = 0.0;
  std::vector<bool> obstacle;  // the decision, per frame
  monocle::DetectionMetrics metrics;
};

Run run_once(monocle::PreparedHost& host, const monocle::EvalClip& clip,
             const monocle::ClipTruth& truth, ScheduleKind schedule, int threads,
             const Args& args) {
  host.ontology.host.threads = threads;
  monocle::SessionOptions options;
  options.schedule = schedule;
  options.max_frames = args.max_frames;
  std::vector<monocle::FrameTrace> trace;
  const monocle::RunSummary summary =
      monocle::trace_clip(host, clip, truth, options, trace, nullptr);
  Run run;
  run.frames = summary.frames;
  run.cpu_s = summary.cpu_s;
  run.wall_s = summary.wall_s;
  for (const monocle::FrameTrace& frame : trace) run.obstacle.push_back(frame.obstacle);
  run.metrics = monocle::score_clip(truth.labels, monocle::outcomes_of(trace));
  return run;
}

// One clip at one size: every repetition of every schedule.
struct Measured {
  std::string clip;
  uint64_t frames = 0;
  std::map<ScheduleKind, std::vector<Run>> runs;
  std::vector<Run> one_thread;  // adaptive, host.threads 1, pinned to one CPU
  bool labelled = false;

  [[nodiscard]] double median_cpu_s(ScheduleKind kind) const {
    std::vector<double> values;
    for (const Run& run : runs.at(kind)) values.push_back(run.cpu_s);
    return monocle::bench::median(values);
  }
  [[nodiscard]] double median_one_thread_wall_s() const {
    std::vector<double> values;
    for (const Run& run : one_thread) values.push_back(run.wall_s);
    return monocle::bench::median(values);
  }
  [[nodiscard]] double median_one_thread_cpu_s() const {
    std::vector<double> values;
    for (const Run& run : one_thread) values.push_back(run.cpu_s);
    return monocle::bench::median(values);
  }
  [[nodiscard]] uint64_t identical(ScheduleKind kind) const {
    const std::vector<bool>& base = runs.at(ScheduleKind::all_threads).front().obstacle;
    const std::vector<bool>& other = runs.at(kind).front().obstacle;
    uint64_t same = 0;
    for (size_t i = 0; i < base.size() && i < other.size(); ++i) same += base[i] == other[i];
    return same;
  }
  // Replays are deterministic: every repetition of a schedule decides alike.
  [[nodiscard]] bool repeatable() const {
    for (const auto& [kind, reps] : runs) {
      for (const Run& run : reps) {
        if (run.obstacle != reps.front().obstacle) return false;
      }
    }
    return std::ranges::all_of(one_thread, [&](const Run& run) {
      return run.obstacle == runs.at(ScheduleKind::adaptive).front().obstacle;
    });
  }
};

Measured measure(monocle::PreparedHost& host, monocle::EvalClip clip, const Reencoded& video,
                 const Args& args) {
  // The camera of the crop: its danger rule judges the labels as the
  // clip's own does, its field of view is the crop's.
  if (video.camera) clip.camera = video.camera;
  const monocle::ClipTruth truth = monocle::read_clip_truth(clip);
  clip.source = video.video;
  Measured measured;
  measured.clip = clip.name;
  measured.labelled =
      std::any_of(truth.labels.begin(), truth.labels.end(),
                  [](const monocle::FrameLabel& l) { return l.obstacle.has_value(); });
  const int threads = host.ontology.host.threads;
  for (int rep = 0; rep < args.repetitions; ++rep) {
    // Interleaved, so the load other programs put on the machine drifts
    // over every schedule alike.
    for (const ScheduleKind kind : kSchedules) {
      measured.runs[kind].push_back(run_once(host, clip, truth, kind, threads, args));
    }
    const monocle::bench::OneCore pinned;
    measured.one_thread.push_back(run_once(host, clip, truth, ScheduleKind::adaptive, 1, args));
  }
  host.ontology.host.threads = threads;
  measured.frames = measured.runs.at(ScheduleKind::all_threads).front().frames;
  return measured;
}

double ms_per_frame(double cpu_s, uint64_t frames) {
  return cpu_s * 1e3 / static_cast<double>(std::max<uint64_t>(frames, 1));
}

std::string share(uint64_t part, uint64_t whole) {
  return fmt::format("{:.1f} %", 100.0 * static_cast<double>(part) /
                                     static_cast<double>(std::max<uint64_t>(whole, 1)));
}

std::string verdict(bool met) {
  return met ? "**met**" : "**not met**";
}

std::string f1_text(const std::optional<double>& f1) {
  return f1 ? fmt::format("{:.3f}", *f1) : std::string("-");
}

// Totals of one size over its clips: CPU and wall summed from each clip's
// medians, so a long clip weighs by its frames.
struct SizeTotals {
  std::string size;
  size_t clips = 0;
  uint64_t frames = 0;
  std::map<ScheduleKind, double> cpu_s;
  double one_thread_wall_s = 0.0;
  double one_thread_cpu_s = 0.0;
  uint64_t identical = 0;
  uint64_t sequential_identical = 0;
  std::vector<double> ratios;  // per clip
  std::map<ScheduleKind, std::vector<monocle::DetectionMetrics>> metrics;
  size_t labelled_clips = 0;
  bool repeatable = true;

  [[nodiscard]] double ratio() const {
    const double all = cpu_s.at(ScheduleKind::all_threads);
    return all > 0.0 ? cpu_s.at(ScheduleKind::adaptive) / all : 0.0;
  }
  [[nodiscard]] double fps() const {
    return one_thread_wall_s > 0.0 ? static_cast<double>(frames) / one_thread_wall_s : 0.0;
  }
  [[nodiscard]] std::optional<double> f1(ScheduleKind kind) const {
    const auto found = metrics.find(kind);
    if (found == metrics.end()) return std::nullopt;
    std::vector<const monocle::DetectionMetrics*> pooled;
    for (const monocle::DetectionMetrics& m : found->second) pooled.push_back(&m);
    return monocle::pool(pooled).f1;
  }
};

std::string first_line_of(const fs::path& file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) == 0) {
      const size_t colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  }
  return "unknown";
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one;
  std::string five;
  std::string fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

void print_row(const FrameSize& size, const Measured& m) {
  const double adaptive = m.median_cpu_s(ScheduleKind::adaptive);
  const double all = m.median_cpu_s(ScheduleKind::all_threads);
  const double wall = m.median_one_thread_wall_s();
  fmt::print(
      "| {} | {} | {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.0f} | {:.2f} | {} ({}) |{}\n",
      size.name(), m.clip, m.frames, ms_per_frame(adaptive, m.frames), ms_per_frame(all, m.frames),
      ms_per_frame(m.median_cpu_s(ScheduleKind::sequential), m.frames),
      all > 0.0 ? adaptive / all : 0.0, wall > 0.0 ? static_cast<double>(m.frames) / wall : 0.0,
      ms_per_frame(m.median_one_thread_cpu_s(), m.frames), m.identical(ScheduleKind::adaptive),
      share(m.identical(ScheduleKind::adaptive), m.frames),
      m.repeatable() ? "" : " decisions varied between repetitions!");
}

void add(SizeTotals& totals, const Measured& m) {
  ++totals.clips;
  totals.frames += m.frames;
  for (const ScheduleKind kind : kSchedules) {
    totals.cpu_s[kind] += m.median_cpu_s(kind);
    if (m.labelled) totals.metrics[kind].push_back(m.runs.at(kind).front().metrics);
  }
  totals.labelled_clips += m.labelled ? 1 : 0;
  totals.one_thread_wall_s += m.median_one_thread_wall_s();
  totals.one_thread_cpu_s += m.median_one_thread_cpu_s();
  totals.identical += m.identical(ScheduleKind::adaptive);
  totals.sequential_identical += m.identical(ScheduleKind::sequential);
  const double all = m.median_cpu_s(ScheduleKind::all_threads);
  totals.ratios.push_back(all > 0.0 ? m.median_cpu_s(ScheduleKind::adaptive) / all : 0.0);
  totals.repeatable = totals.repeatable && m.repeatable();
}

void print_totals(const SizeTotals& t) {
  fmt::print(
      "| {} | **total, {} clip{}** | {} | {:.2f} | {:.2f} | {:.2f} | {:.2f} (per-clip median "
      "{:.2f}) | "
      "{:.0f} | {:.2f} | {} ({}) |\n",
      t.size, t.clips, t.clips == 1 ? "" : "s", t.frames,
      ms_per_frame(t.cpu_s.at(ScheduleKind::adaptive), t.frames),
      ms_per_frame(t.cpu_s.at(ScheduleKind::all_threads), t.frames),
      ms_per_frame(t.cpu_s.at(ScheduleKind::sequential), t.frames), t.ratio(),
      monocle::bench::median(t.ratios), t.fps(), ms_per_frame(t.one_thread_cpu_s, t.frames),
      t.identical, share(t.identical, t.frames));
}

void print_targets(const std::vector<SizeTotals>& sizes) {
  fmt::print("\n| target | {} |\n|---|", [&] {
    std::string header;
    for (const SizeTotals& t : sizes) header += (header.empty() ? "" : " | ") + t.size;
    return header;
  }());
  for (size_t i = 0; i < sizes.size(); ++i) fmt::print("---|");
  fmt::print("\n| adaptive CPU <= {:.2f} x all-threads |", kCpuRatioTarget);
  for (const SizeTotals& t : sizes) {
    fmt::print(" {:.2f}: {} |", t.ratio(), verdict(t.ratio() <= kCpuRatioTarget));
  }
  fmt::print("\n| >= {:.1f} % of decisions identical to all-threads |", kIdenticalTarget * 100.0);
  for (const SizeTotals& t : sizes) {
    const double part =
        static_cast<double>(t.identical) / static_cast<double>(std::max<uint64_t>(t.frames, 1));
    fmt::print(" {}: {} |", share(t.identical, t.frames), verdict(part >= kIdenticalTarget));
  }
  fmt::print("\n| F1 of adaptive not lower than all-threads' (labelled clips pooled) |");
  for (const SizeTotals& t : sizes) {
    const auto adaptive = t.f1(ScheduleKind::adaptive);
    const auto all = t.f1(ScheduleKind::all_threads);
    if (!adaptive || !all) {
      fmt::print(" {} |", t.labelled_clips == 0 ? "no labelled clip"
                                                : "no F1: no obstacle labelled or reported");
      continue;
    }
    fmt::print(" {} vs {} ({} clip{}): {} |", f1_text(adaptive), f1_text(all), t.labelled_clips,
               t.labelled_clips == 1 ? "" : "s", verdict(*adaptive >= *all));
  }
  fmt::print("\n| 640x480 adaptive >= {:.0f} fps on one core |", kFpsTarget);
  for (const SizeTotals& t : sizes) {
    // Wall time on a core other programs share too; 1000 / CPU ms per frame
    // is what the core would allow were it ours alone (inferred, not timed).
    const double cpu_bound = 1e3 / std::max(ms_per_frame(t.one_thread_cpu_s, t.frames), 1e-9);
    if (t.size == "640x480") {
      fmt::print(" {:.0f} fps wall: {}; CPU-bound {:.0f} fps |", t.fps(),
                 verdict(t.fps() >= kFpsTarget), cpu_bound);
    } else {
      fmt::print(" ({:.0f} fps wall; CPU-bound {:.0f}) |", t.fps(), cpu_bound);
    }
  }
  fmt::print(
      "\n\nNot measured by this benchmark: live p99 latency (a live source), start-up "
      "time of `check`, `plugins` and `--version`.\n");
  for (const SizeTotals& t : sizes) {
    fmt::print(
        "{}: sequential decisions identical to all-threads on {} of {} frames; F1 "
        "sequential {}.{}\n",
        t.size, t.sequential_identical, t.frames, f1_text(t.f1(ScheduleKind::sequential)),
        t.repeatable ? "" : " Decisions varied between repetitions of one schedule!");
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse_args(argc, argv);
  // The table goes to stdout; the host's logs to stderr, where they belong.
  spdlog::set_default_logger(spdlog::stderr_color_mt("bench"));
  const fs::path folder = args.keep.value_or(
      fs::temp_directory_path() / fmt::format("bench_measure-{}", static_cast<long>(getpid())));
  // Only the folder of our own making is removed at the end.
  const auto remove_folder = [&]() {
    if (!args.keep) fs::remove_all(folder);
  };
  try {
    const std::vector<monocle::EvalClip> clips = benchmark_clips(args);
    if (clips.empty()) {
      std::cerr << "bench_measure: no clip to run under " << fs::absolute(args.root)
                << " (run from the source root, or give --root)\n";
      return 1;
    }
    monocle::HostSetupOptions setup;
    setup.config = args.config.value_or(args.root / "config" / "ontology.yaml");
    if (args.plugins) setup.plugin_paths.push_back(*args.plugins);
    monocle::PreparedHost host = monocle::prepare_host(setup);

    fs::create_directories(folder);
    // Every clip at every size, encoded before anything is measured.
    std::map<std::pair<std::string, std::string>, Reencoded> videos;
    for (const FrameSize& size : args.sizes) {
      for (const monocle::EvalClip& clip : clips) {
        videos[{clip.name, size.name()}] = reencode(clip, size, folder, host.ontology.camera);
      }
    }

    fmt::print("machine: {} CPUs ({} usable), {}; load average at start {}\n",
               std::thread::hardware_concurrency(), sysconf(_SC_NPROCESSORS_ONLN),
               first_line_of("/proc/cpuinfo", "model name"), load_average());
    fmt::print("ontology: {} (host.threads {}), {} repetition(s) interleaved, medians{}\n\n",
               setup.config.string(), host.ontology.host.threads, args.repetitions,
               args.max_frames ? fmt::format(", first {} frames of each clip", *args.max_frames)
                               : std::string());
    fmt::print(
        "| size | clip | frames | adaptive CPU ms/frame | all-threads CPU ms/frame | sequential "
        "CPU ms/frame | adaptive / all-threads | adaptive fps, 1 thread, 1 core | that run's "
        "CPU ms/frame | decisions identical to all-threads |\n");
    fmt::print("|---|---|---|---|---|---|---|---|---|---|\n");
    std::vector<SizeTotals> totals;
    for (const FrameSize& size : args.sizes) {
      SizeTotals size_totals;
      size_totals.size = size.name();
      for (const monocle::EvalClip& clip : clips) {
        const Measured measured = measure(host, clip, videos.at({clip.name, size.name()}), args);
        print_row(size, measured);
        std::fflush(stdout);
        add(size_totals, measured);
      }
      print_totals(size_totals);
      totals.push_back(size_totals);
    }
    print_targets(totals);
    fmt::print("load average at end {}\n", load_average());
    if (args.keep) fmt::print("re-encoded clips kept in {}\n", folder.string());
  } catch (const std::exception& error) {
    std::cerr << "bench_measure: " << error.what() << "\n";
    remove_folder();
    return 1;
  }
  remove_folder();
  return 0;
}
