// The agent project template (sdk/template/, installed as
// share/monocle/template/) filled in for one agent name: what
// `monocle new-agent NAME` writes.
#ifndef MONOCLE_APP_AGENT_TEMPLATE_HPP
#define MONOCLE_APP_AGENT_TEMPLATE_HPP

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace monocle::app {

// Why `name` cannot name an agent, or nothing when it can. It becomes the
// agent id ([a-z0-9_]+, the ABI's rule), a C++ namespace and part of the
// plugin's file name, so: a lower-case C identifier, no leading or doubled
// underscore (reserved in C++), not a C++ keyword.
std::optional<std::string> agent_name_problem(std::string_view name);

// The placeholders in the template's files: {{name}} the id itself,
// {{NAME}} in upper case (include guards), {{ClassName}} in CamelCase with
// "Agent" appended (wall_near -> WallNearAgent).
std::string fill_placeholders(std::string text, std::string_view name);

// Copies every file under `template_dir` to the same place under `out`,
// placeholders filled. `out` must not exist or be an empty folder; the copy
// is made beside it and renamed into place, so a failure leaves no half
// project. Returns the number of files written; throws
// std::filesystem::filesystem_error or std::runtime_error.
std::size_t write_agent_project(const std::filesystem::path& template_dir,
                                const std::filesystem::path& out, std::string_view name);

}  // namespace monocle::app

#endif
