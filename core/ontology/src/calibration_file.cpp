// The calibration file (docs/calibration.md): read with the ontology's strict
// reader, so every problem is reported at once with file:line:column, and
// written by `monocle calibrate-confidence` in the same shape.
#include "monocle/base/input_file.hpp"
#include "monocle/ontology/confidence_calibration.hpp"

#include "ontology_text.hpp"
#include "ontology_yaml.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <limits>

namespace monocle {
// Named, not anonymous: the role is compiled as one unit, where an anonymous
// namespace would merge with the ontology parser's.
namespace calibration_file {

using ontology_text::in_quotes;
using ontology_yaml::Entry;
using ontology_yaml::Reader;
using ontology_yaml::Scope;

constexpr int kFormatVersion = 1;
constexpr double kMaxLogOdds = 100.0;
constexpr double kMaxFusedWeight = 100.0;
constexpr int kMaxKnots = 1000;

constexpr std::array<std::string_view, 5> kTopKeys{"format", "command", "fitted_on", "fused_bias",
                                                   "agents"};
constexpr std::array<std::string_view, 7> kAgentKeys{
    "version", "fused_weight", "distance_error", "ttc_error", "any", "obstacle", "clear"};
constexpr double kMaxRelativeError = 1000.0;
constexpr std::array<std::string_view, 6> kMapKeys{"method",     "a",           "b",
                                                   "confidence", "probability", "samples"};
constexpr std::array<std::string_view, 2> kMethods{"isotonic", "platt"};

// A list of numbers in [0, 1], each non-decreasing on the one before.
std::optional<std::vector<double>> read_rising_list(const Entry& entry, const Scope& scope,
                                                    Reader& reader) {
  if (!entry.value.IsSequence() || entry.value.size() == 0 ||
      entry.value.size() > static_cast<size_t>(kMaxKnots)) {
    reader.error(entry.value_mark, scope.key_phrase(entry.key) + " must be a list of 1 to " +
                                       std::to_string(kMaxKnots) + " numbers in [0, 1], got " +
                                       ontology_yaml::describe(entry.value));
    return std::nullopt;
  }
  std::vector<double> numbers;
  for (const YAML::Node& item : entry.value) {
    const std::optional<double> number = ontology_yaml::may_be_typed_scalar(item)
                                             ? ontology_text::parse_number(item.Scalar())
                                             : std::nullopt;
    if (!number || *number < 0.0 || *number > 1.0 ||
        (!numbers.empty() && *number < numbers.back())) {
      reader.error(ontology_yaml::to_source_mark(item.Mark()),
                   scope.key_phrase(entry.key) +
                       " must hold numbers in [0, 1], each at least the one before, got " +
                       ontology_yaml::describe(item));
      return std::nullopt;
    }
    numbers.push_back(*number);
  }
  return numbers;
}

std::optional<ConfidenceMap> read_map(const Entry& section, const std::string& agent_id,
                                      Reader& reader) {
  const std::string name = in_quotes(section.key) + " of agent " + in_quotes(agent_id);
  if (!section.value.IsMap()) {
    reader.error(section.value_mark, name +
                                         " must be a mapping with 'method' and its values, got " +
                                         ontology_yaml::describe(section.value));
    return std::nullopt;
  }
  const Scope scope{name};
  ConfidenceMap map;
  bool has_method = false;
  bool has_a = false;
  bool has_b = false;
  bool valid = true;
  std::optional<std::vector<double>> knot_confidence;
  std::optional<std::vector<double>> knot_probability;
  const size_t errors_before = reader.error_count();
  for (const Entry& entry : reader.entries(section.value, scope, kMapKeys)) {
    if (entry.key == "method") {
      if (const auto method = reader.read_choice(entry, scope, kMethods)) {
        map.method = *method == "isotonic" ? CalibrationMethod::isotonic : CalibrationMethod::platt;
        has_method = true;
      }
    } else if (entry.key == "a") {
      map.a = reader.read_number(entry, scope, -kMaxLogOdds, kMaxLogOdds).value_or(1.0);
      has_a = true;
    } else if (entry.key == "b") {
      map.b = reader.read_number(entry, scope, -kMaxLogOdds, kMaxLogOdds).value_or(0.0);
      has_b = true;
    } else if (entry.key == "confidence") {
      knot_confidence = read_rising_list(entry, scope, reader);
    } else if (entry.key == "probability") {
      knot_probability = read_rising_list(entry, scope, reader);
    } else if (entry.key == "samples") {
      map.samples = static_cast<uint64_t>(
          reader.read_int(entry, scope, 0, std::numeric_limits<int>::max()).value_or(0));
    }
  }
  valid = reader.error_count() == errors_before;
  if (!has_method) {
    reader.error(section.key_mark, name + " needs 'method: isotonic' or 'method: platt'");
    return std::nullopt;
  }
  if (map.method == CalibrationMethod::platt && (!has_a || !has_b)) {
    reader.error(section.key_mark, name + " (platt) needs both 'a' and 'b'");
    return std::nullopt;
  }
  if (map.method == CalibrationMethod::isotonic) {
    if (!knot_confidence || !knot_probability ||
        knot_confidence->size() != knot_probability->size()) {
      if (valid) {
        reader.error(section.key_mark, name +
                                           " (isotonic) needs 'confidence' and 'probability' "
                                           "lists of the same length");
      }
      return std::nullopt;
    }
    map.knot_confidence = std::move(*knot_confidence);
    map.knot_probability = std::move(*knot_probability);
  }
  if (!valid) return std::nullopt;
  return map;
}

AgentCalibration read_agent(const Entry& listed, Reader& reader) {
  AgentCalibration agent;
  agent.agent_id = listed.key;
  agent.mark = listed.key_mark;
  const std::string name = "agent " + in_quotes(agent.agent_id);
  if (!ontology_text::is_identifier(agent.agent_id)) {
    reader.error(listed.key_mark, name + " is not a valid agent id ([a-z0-9_]+)");
  }
  if (!reader.expect_mapping(listed.value, listed.value_mark, name, kAgentKeys)) return agent;
  const Scope scope{name};
  for (const Entry& entry : reader.entries(listed.value, scope, kAgentKeys)) {
    if (entry.key == "version") {
      agent.version = reader.read_text(entry, scope).value_or("");
    } else if (entry.key == "fused_weight") {
      agent.fused_weight = reader.read_number(entry, scope, 0.0, kMaxFusedWeight).value_or(1.0);
    } else if (entry.key == "distance_error") {
      agent.distance_error = reader.read_number(entry, scope, 0.0, kMaxRelativeError);
    } else if (entry.key == "ttc_error") {
      agent.ttc_error = reader.read_number(entry, scope, 0.0, kMaxRelativeError);
    } else if (entry.key == "any") {
      agent.any_answer = read_map(entry, agent.agent_id, reader);
    } else if (entry.key == "obstacle") {
      agent.obstacle_answer = read_map(entry, agent.agent_id, reader);
    } else if (entry.key == "clear") {
      agent.clear_answer = read_map(entry, agent.agent_id, reader);
    }
  }
  if (agent.version.empty()) {
    reader.error(listed.key_mark, name + " needs 'version': the plugin version it was fitted for");
  }
  const bool split = agent.obstacle_answer.has_value() || agent.clear_answer.has_value();
  if (!agent.any_answer && !(agent.obstacle_answer && agent.clear_answer) && !reader.has_errors()) {
    reader.error(listed.key_mark,
                 name + (split ? " needs both 'obstacle' and 'clear' maps"
                               : " needs a map: 'any', or 'obstacle' and 'clear'"));
  }
  return agent;
}

void read_fitted_on(const Entry& entry, ConfidenceCalibration& calibration, Reader& reader) {
  if (!entry.value.IsSequence()) {
    reader.error(entry.value_mark, "'fitted_on' must be a list of clip names, got " +
                                       ontology_yaml::describe(entry.value));
    return;
  }
  for (const YAML::Node& item : entry.value) {
    if (!item.IsScalar() || item.Scalar().empty()) {
      reader.error(ontology_yaml::to_source_mark(item.Mark()),
                   "'fitted_on' must hold clip names, got " + ontology_yaml::describe(item));
      continue;
    }
    calibration.fitted_on.push_back(item.Scalar());
  }
}

ConfidenceCalibration read_calibration(const YAML::Node& root, const std::filesystem::path& file) {
  Reader reader(file);
  ConfidenceCalibration calibration;
  calibration.file = file;
  if (!root.IsMap()) {
    reader.error(ontology_yaml::to_source_mark(root.Mark()),
                 "a calibration file must be a mapping with keys " + ontology_text::join(kTopKeys) +
                     "; got " + ontology_yaml::describe(root) +
                     ". Write one with `monocle calibrate-confidence`");
    throw InputError(reader.take_diagnostics());
  }
  bool has_format = false;
  bool has_agents = false;
  const Scope scope{};
  for (const Entry& entry : reader.entries(root, scope, kTopKeys)) {
    if (entry.key == "format") {
      has_format = true;
      if (reader.read_int(entry, scope, kFormatVersion, kFormatVersion).has_value()) continue;
    } else if (entry.key == "command") {
      // Informative only (named in the stale-entry warning): may be empty.
      if (entry.value.IsScalar()) {
        calibration.command = entry.value.Scalar();
      } else if (!entry.value.IsNull()) {
        reader.error(entry.value_mark,
                     "'command' must be text, got " + ontology_yaml::describe(entry.value));
      }
    } else if (entry.key == "fitted_on") {
      read_fitted_on(entry, calibration, reader);
    } else if (entry.key == "fused_bias") {
      calibration.fused_bias =
          reader.read_number(entry, scope, -kMaxLogOdds, kMaxLogOdds).value_or(0.0);
    } else if (entry.key == "agents") {
      has_agents = true;
      if (!reader.expect_mapping(entry.value, entry.value_mark, "'agents'", {})) continue;
      for (const Entry& listed : reader.entries(entry.value, Scope{"'agents'"})) {
        calibration.agents.push_back(read_agent(listed, reader));
      }
    }
  }
  const SourceMark start = ontology_yaml::to_source_mark(root.Mark());
  if (!has_format) reader.error(start, "missing required key 'format'; add 'format: 1'");
  if (!has_agents) reader.error(start, "missing required key 'agents'");
  if (reader.has_errors()) throw InputError(reader.take_diagnostics());
  return calibration;
}

std::string number(double value) {
  return ontology_text::format_number(value);
}

std::string list_text(const std::vector<double>& values) {
  std::string text = "[";
  for (size_t i = 0; i < values.size(); ++i) text += (i == 0 ? "" : ", ") + number(values[i]);
  return text + "]";
}

std::string map_text(std::string_view key, const ConfidenceMap& map) {
  if (map.method == CalibrationMethod::platt) {
    return fmt::format("    {}: {{method: platt, a: {}, b: {}, samples: {}}}\n", key, number(map.a),
                       number(map.b), map.samples);
  }
  return fmt::format(
      "    {}:\n      method: isotonic\n      samples: {}\n      confidence: {}\n"
      "      probability: {}\n",
      key, map.samples, list_text(map.knot_confidence), list_text(map.knot_probability));
}

// A YAML double-quoted scalar.
std::string yaml_quoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

}  // namespace calibration_file

using calibration_file::map_text;
using calibration_file::number;
using calibration_file::read_calibration;
using calibration_file::yaml_quoted;

ConfidenceCalibration load_confidence_calibration(const std::filesystem::path& file,
                                                  std::string_view given_by) {
  return parse_confidence_calibration(
      read_input_file(file, "calibration", given_by, kMaxConfigBytes), file);
}

ConfidenceCalibration parse_confidence_calibration(const std::string& text,
                                                   const std::filesystem::path& file) {
  ontology_yaml::check_document_shape(text, file, "a calibration");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw InputError({Diagnostic{file, ontology_yaml::to_source_mark(error.mark),
                                 "YAML syntax error: " + error.msg}});
  }
  return read_calibration(root, file);
}

std::string confidence_calibration_text(const ConfidenceCalibration& calibration) {
  std::string text =
      "# Confidence calibration for monocle's arbiters: per agent, the measured\n"
      "# probability that its obstacle answer is right given its confidence\n"
      "# (docs/calibration.md). Written by the command below; do not edit by hand,\n"
      "# run it again.\n";
  text += fmt::format("format: {}\n", calibration_file::kFormatVersion);
  text += "command: " + yaml_quoted(calibration.command) + "\n";
  text += "fitted_on:\n";
  for (const std::string& clip : calibration.fitted_on) text += "  - " + yaml_quoted(clip) + "\n";
  if (calibration.fitted_on.empty()) text.replace(text.size() - 1, 1, " []\n");
  text += "fused_bias: " + number(calibration.fused_bias) + "\n";
  text += "agents:\n";
  for (const AgentCalibration& agent : calibration.agents) {
    text += "  " + agent.agent_id + ":\n";
    text += "    version: " + yaml_quoted(agent.version) + "\n";
    text += "    fused_weight: " + number(agent.fused_weight) + "\n";
    if (agent.distance_error && std::isfinite(*agent.distance_error))
      text += "    distance_error: " + number(*agent.distance_error) + "\n";
    if (agent.ttc_error && std::isfinite(*agent.ttc_error))
      text += "    ttc_error: " + number(*agent.ttc_error) + "\n";
    if (agent.any_answer) text += map_text("any", *agent.any_answer);
    if (agent.obstacle_answer) text += map_text("obstacle", *agent.obstacle_answer);
    if (agent.clear_answer) text += map_text("clear", *agent.clear_answer);
  }
  if (calibration.agents.empty()) text.replace(text.size() - 1, 1, " {}\n");
  return text;
}

}  // namespace monocle
