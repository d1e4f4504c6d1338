// Option parsing shared by the sub-commands (Boost.Program_options).
#ifndef MONOCLE_APP_OPTIONS_HPP
#define MONOCLE_APP_OPTIONS_HPP

#include <boost/program_options.hpp>

#include <string>
#include <vector>

namespace monocle::app {

// Parses `args` against `description`; returns false (after printing help)
// when --help was asked for. Throws boost::program_options::error.
bool parse_options(const std::string& command, const std::vector<std::string>& args,
                   const boost::program_options::options_description& description,
                   boost::program_options::variables_map& values);

}  // namespace monocle::app

#endif
