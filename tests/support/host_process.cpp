#include "host_process.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <unistd.h>
#include <atomic>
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

}  // namespace monocle::test
