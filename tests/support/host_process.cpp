#include "host_process.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>

#include <unistd.h>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

namespace monocle::test {
namespace {

std::string quoted(const std::string& arg) {
  std::string out = "'";
  for (const char c : arg) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

}  // namespace

HostRun run_host(const std::vector<std::string>& args) {
  const TempDir capture;
  std::string command = quoted(MONOCLE_HOST_BINARY);
  for (const std::string& arg : args) {
    command += ' ';
    command += quoted(arg);
  }
  command += " > " + quoted((capture / "stdout").string()) + " 2> " +
             quoted((capture / "stderr").string()) + " < /dev/null";
  const int status = std::system(command.c_str());
  HostRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.out = read_text(capture / "stdout");
  run.err = read_text(capture / "stderr");
  return run;
}

namespace {

// Forks `monocle <args>` with stdout and stderr into files in `capture`;
// the child's process id, or -1 when fork failed.
pid_t start_host(const std::vector<std::string>& args, const TempDir& capture) {
  const std::string out = (capture / "stdout").string();
  const std::string err = (capture / "stderr").string();
  std::vector<std::string> argv_text{MONOCLE_HOST_BINARY};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  argv.reserve(argv_text.size() + 1);
  for (std::string& arg : argv_text) argv.push_back(arg.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int in_fd = ::open("/dev/null", O_RDONLY);
    const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in_fd < 0 || out_fd < 0 || err_fd < 0) ::_exit(126);
    ::dup2(in_fd, STDIN_FILENO);
    ::dup2(out_fd, STDOUT_FILENO);
    ::dup2(err_fd, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

}  // namespace

HostChild::HostChild(const std::vector<std::string>& args) : pid_(start_host(args, capture_)) {
  if (pid_ < 0) ADD_FAILURE() << "fork failed";
}

HostChild::~HostChild() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
}

void HostChild::signal(int signal_number) const {
  if (pid_ > 0) ::kill(pid_, signal_number);
}

HostRun HostChild::wait() {
  HostRun run;
  if (pid_ <= 0) return run;
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.out = read_text(capture_ / "stdout");
  run.err = read_text(capture_ / "stderr");
  return run;
}

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  std::random_device seed;
  path_ = std::filesystem::temp_directory_path() /
          ("monocle-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" +
           std::to_string(seed()));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::filesystem::path plugin_folder_of(const std::filesystem::path& dir,
                                       const std::vector<std::string>& test_plugins) {
  std::filesystem::path folder = dir / "plugins";
  std::filesystem::create_directories(folder);
  for (const std::string& plugin : test_plugins) {
    const std::filesystem::path from = std::filesystem::path(MONOCLE_TEST_PLUGIN_DIR) / plugin;
    std::filesystem::copy_file(from, folder / from.filename(),
                               std::filesystem::copy_options::overwrite_existing);
  }
  return folder;
}

std::vector<nlohmann::json> run_sample(const std::filesystem::path& dir,
                                       const std::string& ontology_yaml,
                                       const std::filesystem::path& plugin_folder, int frames,
                                       const std::vector<std::string>& extra) {
  write_text(dir / "ontology.yaml", ontology_yaml);
  std::vector<std::string> args{"run",
                                "--config",
                                (dir / "ontology.yaml").string(),
                                "--plugin-path",
                                plugin_folder.string(),
                                "--source",
                                std::string(MONOCLE_SOURCE_DIR) + "/tests/data/sample/video.avi",
                                "--max-frames",
                                std::to_string(frames),
                                "--out",
                                (dir / "decisions.jsonl").string(),
                                "--log-level",
                                "warn"};
  args.insert(args.end(), extra.begin(), extra.end());
  const HostRun run = run_host(args);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return read_json_lines(dir / "decisions.jsonl");
}

std::vector<nlohmann::json> read_json_lines(const std::filesystem::path& file) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(file);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    try {
      lines.push_back(nlohmann::json::parse(line));
    } catch (const std::exception& error) {
      ADD_FAILURE() << file << ":" << number << ": not JSON: " << error.what();
    }
  }
  return lines;
}

size_t lines_in(const std::filesystem::path& file) {
  std::ifstream in(file);
  size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  return lines;
}

}  // namespace monocle::test
