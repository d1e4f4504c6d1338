// `monocle run` on the bundled sample with the shipped ontology and agents,
// for the end-to-end tests of the run's outputs (overlay, live view), and
// its decisions without the one field that depends on the machine's timing.
// Header-only: MONOCLE_SOURCE_DIR and MONOCLE_PLUGIN_DIR are the including
// test's (tests/CMakeLists.txt).
#ifndef MONOCLE_TESTS_SUPPORT_SAMPLE_RUN_HPP
#define MONOCLE_TESTS_SUPPORT_SAMPLE_RUN_HPP

#include "host_process.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace monocle::test {

inline HostRun run_sample(const std::filesystem::path& out, const std::vector<std::string>& extra) {
  const std::filesystem::path source = MONOCLE_SOURCE_DIR;
  std::vector<std::string> args{"run",
                                "--config",
                                (source / "config/ontology.yaml").string(),
                                "--source",
                                (source / "tests/data/sample/video.avi").string(),
                                "--imu",
                                (source / "tests/data/sample/imu.csv").string(),
                                "--plugin-path",
                                MONOCLE_PLUGIN_DIR,
                                "--out",
                                out.string(),
                                "--log-level",
                                "error"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_host(args);
}

// The decision lines without the agents' CPU times, as text.
inline std::vector<std::string> decisions_without_timing(const std::filesystem::path& file) {
  std::vector<std::string> lines;
  for (nlohmann::json line : read_json_lines(file)) {
    for (nlohmann::json& agent : line.at("agents")) agent.erase("cpu_ms");
    lines.push_back(line.dump());
  }
  return lines;
}

}  // namespace monocle::test

#endif
