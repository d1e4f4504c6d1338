// Runs the real monocle binary for end-to-end tests and captures its output.
#ifndef MONOCLE_TESTS_HOST_PROCESS_HPP
#define MONOCLE_TESTS_HOST_PROCESS_HPP

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace monocle::test {

struct HostRun {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs `monocle <args>` (the binary the build made), arguments shell-quoted.
HostRun run_host(const std::vector<std::string>& args);

// A fresh, empty folder under the system temp dir, removed by the destructor.
class TempDir {
 public:
  TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  TempDir(TempDir&&) = delete;
  TempDir& operator=(TempDir&&) = delete;
  ~TempDir();
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const {
    return path_ / name;
  }

 private:
  std::filesystem::path path_;
};

// `monocle <args>` started in the background (no shell between), so that a
// test can signal it while it runs. stdin is /dev/null; stdout and stderr
// are captured into files in a folder of its own.
class HostChild {
 public:
  explicit HostChild(const std::vector<std::string>& args);
  HostChild(const HostChild&) = delete;
  HostChild& operator=(const HostChild&) = delete;
  HostChild(HostChild&&) = delete;
  HostChild& operator=(HostChild&&) = delete;
  ~HostChild();  // kills a child still running

  void signal(int signal_number) const;
  // The child's process id, -1 once waited for.
  [[nodiscard]] int pid() const noexcept { return pid_; }
  // Waits for the end; exit_code is 128 + the signal when one killed it.
  HostRun wait();

 private:
  TempDir capture_;
  int pid_ = -1;
};

void write_text(const std::filesystem::path& file, const std::string& text);
std::string read_text(const std::filesystem::path& file);
// Every line of a JSONL file, parsed (a malformed line fails the test with its number).
std::vector<nlohmann::json> read_json_lines(const std::filesystem::path& file);
// Lines in a text file so far (0 if it does not exist yet).
size_t lines_in(const std::filesystem::path& file);
// A plugins folder `dir`/plugins holding copies of the test plugins named
// (paths under MONOCLE_TEST_PLUGIN_DIR, "state/monocle_agent_state_probe.so"),
// for a run that loads exactly those.
std::filesystem::path plugin_folder_of(const std::filesystem::path& dir,
                                       const std::vector<std::string>& test_plugins);
// Runs the host on the first `frames` frames of the bundled sample with the
// ontology `ontology_yaml` (written to `dir`/ontology.yaml), the plugins of
// `plugin_folder` and the options `extra`; expects exit 0 and returns the
// decision lines (`dir`/decisions.jsonl).
std::vector<nlohmann::json> run_sample(const std::filesystem::path& dir,
                                       const std::string& ontology_yaml,
                                       const std::filesystem::path& plugin_folder, int frames,
                                       const std::vector<std::string>& extra = {});

// Waits (bounded: 10 s) until `done` holds; what a test asserts is `done`,
// not the time it took.
template <typename Condition>
bool eventually(Condition done) {
  for (int i = 0; i < 500; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return done();
}

}  // namespace monocle::test

#endif
