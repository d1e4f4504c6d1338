// Checks the ontology against what the plugins declare and completes every
// agent's parameters, so create() always receives one valid value per
// declared parameter.
#include "monocle/ontology/ontology_bind.hpp"

#include "ontology_text.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <string_view>
#include <utility>

namespace monocle {
namespace {

using ontology_text::in_quotes;

// How a value as written reads in a message; a quoted "5" reads as a string.
std::string describe(const ParamValue& given) {
  if (given.type != MONOCLE_PARAM_CHOICE) return given.text;
  const bool looks_typed = ontology_text::parse_number(given.text).has_value() ||
                           ontology_text::parse_bool(given.text).has_value();
  return looks_typed ? "the quoted string " + in_quotes(given.text) : in_quotes(given.text);
}

std::string range_phrase(const ParamSpec& spec) {
  std::string phrase =
      ontology_text::format_number(spec.min) + ".." + ontology_text::format_number(spec.max);
  if (!spec.unit.empty()) phrase += " " + spec.unit;
  return phrase;
}

std::string expectation(const ParamSpec& spec) {
  switch (spec.type) {
    case MONOCLE_PARAM_BOOL:
      return "true or false";
    case MONOCLE_PARAM_INT:
      return "an integer in " + range_phrase(spec);
    case MONOCLE_PARAM_DOUBLE:
      return "a number in " + range_phrase(spec);
    case MONOCLE_PARAM_CHOICE:
      return "one of: " + ontology_text::join(spec.choices);
  }
  return "a valid value";
}

bool in_range(const ParamSpec& spec, double number) {
  return number >= spec.min && number <= spec.max;
}

// The given value converted to the declared type, or nullopt if it does not fit.
std::optional<ParamValue> convert(const ParamSpec& spec, const ParamValue& given) {
  ParamValue value{spec.key, spec.type, 0.0, {}, false};
  switch (spec.type) {
    case MONOCLE_PARAM_BOOL:
      if (given.type != MONOCLE_PARAM_BOOL) return std::nullopt;
      value.number = given.number;
      return value;
    case MONOCLE_PARAM_INT: {
      // "2.0" is refused too: an INT parameter is written as an integer.
      const bool integral = given.type == MONOCLE_PARAM_DOUBLE &&
                            ontology_text::parse_integer(given.text).has_value();
      if (!integral || !in_range(spec, given.number)) return std::nullopt;
      value.number = given.number;
      return value;
    }
    case MONOCLE_PARAM_DOUBLE:
      if (given.type != MONOCLE_PARAM_DOUBLE || !in_range(spec, given.number)) return std::nullopt;
      value.number = given.number;
      return value;
    case MONOCLE_PARAM_CHOICE:
      // Any scalar's text may name a choice (a choice could be "1" or "on").
      if (std::find(spec.choices.begin(), spec.choices.end(), given.text) == spec.choices.end()) {
        return std::nullopt;
      }
      value.text = given.text;
      return value;
  }
  return std::nullopt;
}

ParamValue default_value(const ParamSpec& spec) {
  ParamValue value{spec.key, spec.type, spec.default_number, {}, true};
  if (spec.type == MONOCLE_PARAM_CHOICE) value.text = spec.default_text;
  return value;
}

std::string default_text(const ParamSpec& spec) {
  switch (spec.type) {
    case MONOCLE_PARAM_BOOL:
      return spec.default_number != 0.0 ? "true" : "false";
    case MONOCLE_PARAM_CHOICE:
      return spec.default_text;
    case MONOCLE_PARAM_INT:
    case MONOCLE_PARAM_DOUBLE:
      break;
  }
  return ontology_text::format_number(spec.default_number);
}

SourceMark mark_of(const std::map<std::string, SourceMark>& marks, const std::string& key) {
  const auto found = marks.find(key);
  return found != marks.end() ? found->second : SourceMark{};
}

// Collects the problems of one bind_agents call, and the defaults to log if
// there are none (logging defaults for a configuration that is then refused
// would only add noise above the errors).
struct Binding {
  const std::filesystem::path& file;
  Diagnostics diagnostics;
  std::vector<std::string> defaults_applied;

  void error(SourceMark mark, std::string message) {
    diagnostics.push_back(Diagnostic{file, mark, std::move(message)});
  }
};

// Parameters the shipped agents had before the camera and the danger rule
// became host sections (ABI revision 2): an old ontology that still sets
// one is told where the setting lives now, not merely that it is unknown.
struct MovedParam {
  std::string_view agent;
  std::string_view key;
  std::string_view replacement;
};
constexpr std::array<MovedParam, 4> kMovedParams{{
    {"floor_detection", "camera_height_m", "'camera: {height_m: ...}' at the top level"},
    {"floor_detection", "vertical_fov_deg",
     "'camera: {hfov_deg: ...}' (or fx, fy) at the top level"},
    {"floor_detection", "danger_distance_m", "'danger: {distance_m: ...}' at the top level"},
    {"optical_flow", "ttc_threshold_s", "'danger: {ttc_s: ...}' at the top level"},
}};

std::optional<std::string_view> moved_to(std::string_view agent, std::string_view key) {
  for (const MovedParam& moved : kMovedParams) {
    if (moved.agent == agent && moved.key == key) return moved.replacement;
  }
  return std::nullopt;
}

std::vector<ParamValue> bind_params(const AgentSettings& agent, const AgentSchema& schema,
                                    Binding& binding) {
  std::vector<std::string> declared;
  declared.reserve(schema.params.size());
  for (const ParamSpec& spec : schema.params) declared.push_back(spec.key);

  for (const auto& [key, given] : agent.given_params) {
    if (std::find(declared.begin(), declared.end(), key) != declared.end()) continue;
    if (const auto replacement = moved_to(agent.id, key)) {
      binding.error(mark_of(agent.param_marks, key),
                    "parameter " + in_quotes(key) + " of agent " + in_quotes(agent.id) +
                        " has moved: every agent now shares " + std::string(*replacement) +
                        " (docs/ontology.md); remove it here");
      continue;
    }
    const std::string valid = declared.empty()
                                  ? "it declares no parameters"
                                  : "declared parameters: " + ontology_text::join(declared);
    binding.error(mark_of(agent.param_marks, key), "agent " + in_quotes(agent.id) +
                                                       " does not declare parameter " +
                                                       in_quotes(key) + "; " + valid);
  }

  std::vector<ParamValue> bound;
  bound.reserve(schema.params.size());
  for (const ParamSpec& spec : schema.params) {
    const auto given = agent.given_params.find(spec.key);
    if (given == agent.given_params.end()) {
      bound.push_back(default_value(spec));
      std::string note = "ontology: agent " + in_quotes(agent.id) + " parameter " +
                         in_quotes(spec.key) + " not set, using default " + default_text(spec);
      if (!spec.unit.empty()) note += " (" + spec.unit + ")";
      binding.defaults_applied.push_back(std::move(note));
      continue;
    }
    if (std::optional<ParamValue> value = convert(spec, given->second)) {
      bound.push_back(std::move(*value));
      continue;
    }
    // A list of choices already holds commas, so "; got" keeps it readable.
    const std::string separator = spec.type == MONOCLE_PARAM_CHOICE ? "; got " : ", got ";
    binding.error(mark_of(agent.param_value_marks, spec.key),
                  "parameter " + in_quotes(spec.key) + " of agent " + in_quotes(agent.id) +
                      " must be " + expectation(spec) + separator + describe(given->second));
  }
  return bound;
}

}  // namespace

void bind_agents(Ontology& ontology, const std::vector<AgentSchema>& schemas) {
  std::map<std::string, const AgentSchema*, std::less<>> by_id;
  for (const AgentSchema& schema : schemas) by_id.emplace(schema.id, &schema);

  Binding binding{ontology.file, {}, {}};
  std::vector<std::optional<std::vector<ParamValue>>> bound(ontology.agents.size());
  for (std::size_t i = 0; i < ontology.agents.size(); ++i) {
    const AgentSettings& agent = ontology.agents[i];
    const auto schema = by_id.find(agent.id);
    if (schema != by_id.end()) {
      bound[i] = bind_params(agent, *schema->second, binding);
    } else if (agent.enabled) {
      std::vector<std::string> found;
      found.reserve(by_id.size());
      for (const auto& [id, unused] : by_id) found.push_back(id);
      const std::string available = found.empty() ? "no agent plugins were found"
                                                  : "agents found: " + ontology_text::join(found);
      binding.error(agent.mark,
                    "no plugin provides agent " + in_quotes(agent.id) + "; " + available);
    }
    // A disabled agent without a plugin keeps its settings unchecked against
    // a schema: there is nothing to check them against, and nothing will run.
  }

  if (!binding.diagnostics.empty()) {
    std::stable_sort(binding.diagnostics.begin(), binding.diagnostics.end(),
                     [](const Diagnostic& a, const Diagnostic& b) {
                       return std::pair(a.mark.line, a.mark.column) <
                              std::pair(b.mark.line, b.mark.column);
                     });
    throw InputError(std::move(binding.diagnostics));
  }

  // Only now, with everything valid, change the ontology: a refused binding
  // leaves it as it was.
  for (std::size_t i = 0; i < ontology.agents.size(); ++i) {
    if (bound[i]) ontology.agents[i].params = std::move(*bound[i]);
  }
  for (const std::string& note : binding.defaults_applied) spdlog::info("{}", note);
  for (const auto& [id, schema] : by_id) {
    if (ontology.find_agent(id) == nullptr) {
      spdlog::info("ontology: plugin agent '{}' ({}) is not listed in {}; it will not run", id,
                   schema->library.string(), ontology.file.string());
    }
  }
}

}  // namespace monocle
