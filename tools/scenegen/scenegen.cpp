// scenegen: writes the synthetic evaluation suite (video, labels, IMU and
// camera sidecar per clip, and the manifests for `monocle eval`).
#include <monocle/scenegen/scenarios.hpp>
#include <monocle/scenegen/sequence.hpp>

#include <opencv2/core/utility.hpp>

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <sstream>
#include <string>

namespace {

constexpr const char* kUsage =
    "usage: scenegen --out DIR [--seeds LIST] [--only NAME]\n"
    "       scenegen --print-manifest all|tune|report [--prefix PATH] [--seeds LIST] [--only "
    "NAME]\n"
    "  Renders every scenario once per seed, each seed drawing its own camera height, speed,\n"
    "  distances, lighting (drift, light steps), motion blur and textures, and writes\n"
    "    DIR/<scenario>-s<seed>/{video.avi,labels.csv,imu.csv,camera.yaml}\n"
    "    DIR/manifest.yaml (every clip), DIR/tune.yaml and DIR/report.yaml (the split)\n"
    "  --seeds LIST      comma list of distinct seeds (default 1,2,3,4); the first half of the\n"
    "                    list (rounded up) is the tune side, the rest the report side\n"
    "  --seed N          the same as --seeds N (one seed: no tune/report split)\n"
    "  --only NAME       one scenario (every seed) or one clip (<scenario>-s<seed>)\n"
    "  --print-manifest  print that manifest to stdout instead of rendering, its paths\n"
    "                    prefixed by --prefix (eval/generated*.yaml use ../build/scenarios/)\n";

std::optional<std::vector<uint32_t>> parse_seeds(const std::string& text) {
  std::vector<uint32_t> seeds;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) return std::nullopt;
    char* end = nullptr;
    const unsigned long value = std::strtoul(item.c_str(), &end, 10);
    if (*end != '\0' || item[0] == '-' || value > 0xFFFFFFFFUL) return std::nullopt;
    const auto seed = static_cast<uint32_t>(value);
    if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end()) return std::nullopt;
    seeds.push_back(seed);
  }
  if (seeds.empty()) return std::nullopt;
  return seeds;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out;
  std::string only;
  std::string print_side;
  std::string prefix;
  std::vector<uint32_t> seeds = monocle::scene::default_seeds();
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--out" && has_value) {
      out = argv[++i];
    } else if ((arg == "--seeds" || arg == "--seed") && has_value) {
      const auto parsed = parse_seeds(argv[++i]);
      if (!parsed) {
        std::fprintf(stderr,
                     "scenegen: %s must be a comma list of distinct whole numbers "
                     "0..4294967295\n%s",
                     arg.c_str(), kUsage);
        return 2;
      }
      seeds = *parsed;
    } else if (arg == "--only" && has_value) {
      only = argv[++i];
    } else if (arg == "--print-manifest" && has_value) {
      print_side = argv[++i];
      if (print_side != "all" && print_side != "tune" && print_side != "report") {
        std::fprintf(stderr, "scenegen: --print-manifest takes all, tune or report\n%s", kUsage);
        return 2;
      }
    } else if (arg == "--prefix" && has_value) {
      prefix = argv[++i];
    } else if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else {
      std::fprintf(stderr, "scenegen: unexpected argument '%s'\n%s", arg.c_str(), kUsage);
      return 2;
    }
  }
  if (out.empty() == print_side.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  namespace scene = monocle::scene;
  // One thread (the machine is shared; the suite's time is stated for one),
  // and the frame-sized buffers each frame allocates kept by malloc rather
  // than handed back to the system and faulted in again.
  cv::setNumThreads(0);
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  try {
    std::vector<scene::Scenario> suite = scene::standard_suite(seeds);
    if (!only.empty()) {
      std::erase_if(suite,
                    [&](const auto& s) { return s.name != only && scene::clip_name(s) != only; });
      if (suite.empty()) {
        std::fprintf(stderr, "scenegen: no scenario or clip named '%s'\n", only.c_str());
        return 2;
      }
    }
    if (!print_side.empty()) {
      const scene::SeedSplit split = scene::split_seeds(seeds);
      const std::vector<uint32_t>& side = print_side == "tune"     ? split.tune
                                          : print_side == "report" ? split.report
                                                                   : seeds;
      const auto clips = scene::clips_of_seeds(suite, side);
      if (clips.empty()) {
        std::fprintf(stderr, "scenegen: the %s side has no clips with these seeds\n",
                     print_side.c_str());
        return 2;
      }
      std::fputs(
          scene::manifest_text(clips, "Written by scenegen --print-manifest " + print_side, prefix)
              .c_str(),
          stdout);
      return 0;
    }
    std::filesystem::create_directories(out);
    const auto start = std::chrono::steady_clock::now();
    int frames = 0;
    for (const auto& scenario : suite) {
      const auto clip_start = std::chrono::steady_clock::now();
      scene::write_scenario(scenario, out);
      frames += scenario.frames;
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - clip_start).count();
      std::fprintf(stderr, "%-34s %3d frames  %5.2f s\n", scene::clip_name(scenario).c_str(),
                   scenario.frames, seconds);
    }
    for (const auto& file : scene::write_manifests(suite, seeds, out))
      std::fprintf(stderr, "manifest: %s\n", file.string().c_str());
    const double total =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "%zu clips, %d frames in %.1f s\n", suite.size(), frames, total);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "scenegen: error: %s\n", error.what());
    return 1;
  }
  return 0;
}
