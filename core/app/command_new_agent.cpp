// monocle new-agent NAME [--out DIR]: a new agent project from the installed
// template, ready to build against the installed SDK, test and run.
#include "agent_template.hpp"
#include "commands.hpp"
#include "default_config.hpp"
#include "options.hpp"

#include <monocle/base/install_layout.hpp>

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <system_error>

namespace monocle::app {

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace {

int refuse(const std::string& message) {
  std::fprintf(stderr, "monocle new-agent: error: %s\n", message.c_str());
  return kExitBadInput;
}

// The prefix the next steps build against: the one that holds bin/monocle,
// when it holds the CMake package too (an install, not a build tree).
std::optional<fs::path> installed_prefix() {
  const fs::path prefix = installed_share_folder().parent_path().parent_path();
  std::error_code error;
  if (!fs::is_regular_file(prefix / "lib" / "cmake" / "monocle" / "monocleConfig.cmake", error)) {
    return std::nullopt;
  }
  return prefix;
}

}  // namespace

int new_agent_command(const std::vector<std::string>& args) {
  po::options_description description("monocle new-agent NAME");
  // clang-format off
  description.add_options()
    ("help,h", "show this help")
    ("name", po::value<std::string>(), "the agent's id: lower-case letters, digits and _ (also: monocle new-agent NAME)")
    ("out", po::value<std::string>(), "the folder to make the project in (default ./NAME); must not exist or be empty")
    ("template", po::value<std::string>(), "the template folder (default: the installed share/monocle/template)");
  // clang-format on
  po::positional_options_description positional;
  positional.add("name", 1);
  po::variables_map values;
  if (!parse_options("new-agent", args, description, values, &positional)) return kExitOk;

  const std::optional<std::string> name = optional_text(values, "name");
  if (!name.has_value()) {
    return refuse("give the agent's name: monocle new-agent NAME [--out DIR]");
  }
  if (const std::optional<std::string> problem = agent_name_problem(*name)) {
    return refuse(fmt::format(
        "'{}' cannot name an agent: {}. The name becomes the agent id, a C++ namespace and the "
        "plugin file monocle_agent_<name>.so; use lower-case letters, digits and single _, "
        "starting with a letter (e.g. wall_near)",
        *name, *problem));
  }
  const fs::path out = optional_text(values, "out").value_or(*name);
  std::error_code error;
  if (fs::exists(out, error) && !(fs::is_directory(out, error) && fs::is_empty(out, error))) {
    return refuse(fmt::format(
        "{} exists and is not an empty folder; new-agent never overwrites: give another --out, "
        "or move that one away",
        out.string()));
  }
  const std::optional<std::string> given_template = optional_text(values, "template");
  const fs::path template_dir = given_template.has_value() ? fs::path(*given_template)
                                                           : installed_share_folder() / "template";
  if (!fs::is_regular_file(template_dir / "CMakeLists.txt", error)) {
    return refuse(fmt::format(
        "no agent template in {}: it is installed with the SDK (cmake --install of a build, or "
        "the monocle-dev package); --template DIR names another",
        template_dir.string()));
  }

  const std::size_t files = write_agent_project(template_dir, out, *name);
  const std::optional<fs::path> prefix = installed_prefix();
  // A build tree has no CMake package to build against: say how to get one.
  const std::string package =
      prefix.has_value()
          ? fmt::format(" -DCMAKE_PREFIX_PATH={}", prefix->string())
          : " -DCMAKE_PREFIX_PATH=P   (this monocle is not installed: cmake --install its build "
            "--prefix P first)";
  std::fputs(fmt::format("monocle new-agent: made agent '{0}' in {1} ({2} files). Next:\n"
                         "  cmake -S {1} -B {1}/build{3}\n"
                         "  cmake --build {1}/build -j2 && ctest --test-dir {1}/build\n"
                         "  cd {1} && MONOCLE_PLUGIN_PATH=$PWD/build/plugins monocle check\n"
                         "{1}/README.md says more.\n",
                         *name, out.string(), files, package)
                 .c_str(),
             stdout);
  return kExitOk;
}

}  // namespace monocle::app
