// scenegen: writes the synthetic evaluation suite (video, labels, IMU per
// scenario, and a manifest for `monocle eval`).
#include <monocle/scenegen/scenarios.hpp>
#include <monocle/scenegen/sequence.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace {

constexpr const char* kUsage =
    "usage: scenegen --out DIR [--seed N] [--only NAME]\n"
    "  writes DIR/<scenario>/{video.avi,labels.csv,imu.csv} and DIR/manifest.yaml\n";

}  // namespace

int main(int argc, char** argv) {
  std::string out;
  std::string only;
  uint32_t seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--out" && has_value) {
      out = argv[++i];
    } else if (arg == "--seed" && has_value) {
      char* end = nullptr;
      const unsigned long value = std::strtoul(argv[++i], &end, 10);
      if (*end != '\0' || value > 0xFFFFFFFFUL) {
        std::fprintf(stderr, "scenegen: --seed must be a whole number 0..4294967295\n%s", kUsage);
        return 2;
      }
      seed = static_cast<uint32_t>(value);
    } else if (arg == "--only" && has_value) {
      only = argv[++i];
    } else if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else {
      std::fprintf(stderr, "scenegen: unexpected argument '%s'\n%s", arg.c_str(), kUsage);
      return 2;
    }
  }
  if (out.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  try {
    std::vector<monocle::scene::Scenario> suite = monocle::scene::standard_scenarios(seed);
    if (!only.empty()) {
      std::erase_if(suite, [&](const auto& s) { return s.name != only; });
      if (suite.empty()) {
        std::fprintf(stderr, "scenegen: no scenario named '%s'\n", only.c_str());
        return 2;
      }
    }
    std::filesystem::create_directories(out);
    for (const auto& scenario : suite) {
      const auto start = std::chrono::steady_clock::now();
      monocle::scene::write_scenario(scenario, out, seed);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "%-30s %3d frames  %.2f s\n", scenario.name.c_str(), scenario.frames,
                   seconds);
    }
    monocle::scene::write_manifest(suite, out);
    std::fprintf(stderr, "manifest: %s/manifest.yaml\n", out.c_str());
  } catch (const std::exception& error) {
    std::fprintf(stderr, "scenegen: error: %s\n", error.what());
    return 1;
  }
  return 0;
}
