#include "options.hpp"

#include "commands.hpp"

#include <monocle/base/diagnostics.hpp>

#include <spdlog/spdlog.h>

#include <iostream>

namespace monocle::app {

namespace po = boost::program_options;

bool parse_options(const std::string& command, const std::vector<std::string>& args,
                   const po::options_description& description, po::variables_map& values,
                   const po::positional_options_description* positional) {
  po::command_line_parser parser(args);
  parser.options(description);
  if (positional != nullptr) parser.positional(*positional);
  po::store(parser.run(), values);
  if (values.count("help") > 0) {
    std::cout << "usage: monocle " << command << " [options]\n\n" << description << '\n';
    return false;
  }
  po::notify(values);
  if (values.count("log-level") > 0) set_log_level(values["log-level"].as<std::string>());
  return true;
}

void set_log_level(const std::string& level) {
  const spdlog::level::level_enum parsed = spdlog::level::from_str(level);
  if (parsed == spdlog::level::off && level != "off") {
    throw po::error("--log-level '" + level + "': use trace, debug, info, warn, error or off");
  }
  spdlog::set_level(parsed);
}

std::vector<std::filesystem::path> plugin_folders(
    const boost::program_options::variables_map& values) {
  if (values.count("plugin-path") == 0) return {};
  const auto& given = values["plugin-path"].as<std::vector<std::string>>();
  return {given.begin(), given.end()};
}

std::optional<std::string> optional_text(const boost::program_options::variables_map& values,
                                         const char* name) {
  if (values.count(name) == 0) return std::nullopt;
  return values[name].as<std::string>();
}

}  // namespace monocle::app
