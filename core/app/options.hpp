// Option parsing shared by the sub-commands (Boost.Program_options).
#ifndef MONOCLE_APP_OPTIONS_HPP
#define MONOCLE_APP_OPTIONS_HPP

#include <boost/program_options.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace monocle::app {

// Parses `args` against `description`; returns false (after printing help)
// when --help was asked for. Throws boost::program_options::error.
// `positional`, when given, names the options that arguments without a
// leading -- fill in order (`monocle plugins optical_flow`).
bool parse_options(
    const std::string& command, const std::vector<std::string>& args,
    const boost::program_options::options_description& description,
    boost::program_options::variables_map& values,
    const boost::program_options::positional_options_description* positional = nullptr);

// Every --plugin-path given, in order.
std::vector<std::filesystem::path> plugin_folders(
    const boost::program_options::variables_map& values);

// The text option `name` if it was given.
std::optional<std::string> optional_text(const boost::program_options::variables_map& values,
                                         const char* name);

}  // namespace monocle::app

#endif
