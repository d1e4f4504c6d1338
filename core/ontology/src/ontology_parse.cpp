// Structural validation of the ontology YAML: keys, types and ranges, with no
// knowledge of plugins (that is bind_agents' job, in ontology_bind.cpp).
#include "monocle/ontology/ontology_parse.hpp"

#include "monocle/base/input_file.hpp"
#include "monocle/ontology/schedule_names.hpp"

#include "ontology_geometry.hpp"
#include "ontology_text.hpp"
#include "ontology_yaml.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <system_error>

namespace monocle {
namespace {

using ontology_text::in_quotes;

using ontology_yaml::Entry;
using ontology_yaml::Reader;
using ontology_yaml::Scope;

constexpr int kFormatVersion = 1;
constexpr int kMaxThreads = 64;
constexpr int kMaxQuarantineAfter = 1000;
constexpr int kMaxPeriod = 1000;
constexpr double kMaxWeight = 100.0;

constexpr std::array<std::string_view, 5> kTopLevelKeys{"version", "host", "camera", "danger",
                                                        "agents"};
constexpr std::array<std::string_view, 10> kHostKeys{
    "plugin_path", "schedule",       "arbiter",          "calibration", "hysteresis",
    "threads",     "opencv_threads", "quarantine_after", "isolation",   "log_level"};
constexpr std::array<std::string_view, 8> kAgentKeys{
    "enabled", "weight", "period", "isolation", "restart", "memory_limit_mb", "params", "plugin"};
constexpr std::array<std::string_view, 2> kPeriodKeys{"min", "max"};
constexpr std::array<std::string_view, 2> kRestartKeys{"max", "backoff_s"};
constexpr std::array<std::string_view, 2> kIsolationNames{"in_process", "process"};
constexpr int kMaxRestarts = 100;
constexpr double kMaxBackoffS = 60.0;
constexpr int kMinMemoryLimitMb = 16;
constexpr int kMaxMemoryLimitMb = 1 << 20;  // 1 TiB
constexpr std::array<std::string_view, 3> kArbiterNames{"most_confident", "calibrated", "fused"};
constexpr std::array<std::string_view, 6> kLogLevels{"trace", "debug", "info",
                                                     "warn",  "error", "off"};

// Relative to the YAML's folder, not the working directory, so a file means
// the same thing wherever the host is started from.
std::filesystem::path resolve_path(const std::string& text, const std::filesystem::path& file) {
  const std::filesystem::path path(text);
  if (path.is_absolute()) return path.lexically_normal();
  std::error_code error;
  std::filesystem::path file_folder = std::filesystem::absolute(file, error).parent_path();
  if (error) file_folder = file.parent_path();  // e.g. an unnamed text: stay relative
  return (file_folder / path).lexically_normal();
}

void log_host_defaults(const std::vector<Entry>& given) {
  const HostSettings defaults;
  const auto log_unset = [&](std::string_view key, const std::string& value) {
    const bool set = std::any_of(given.begin(), given.end(),
                                 [&](const Entry& entry) { return entry.key == key; });
    if (!set) spdlog::debug("ontology: host '{}' not set, using default {}", key, value);
  };
  log_unset("plugin_path", "(the host's own plugin folder)");
  log_unset("schedule", "adaptive");
  log_unset("arbiter", "most_confident");
  log_unset("calibration", "(none: confidences as the agents state them)");
  log_unset("hysteresis", ontology_text::format_number(defaults.hysteresis));
  log_unset("threads", std::to_string(defaults.threads));
  log_unset("opencv_threads", std::to_string(defaults.opencv_threads));
  log_unset("quarantine_after", std::to_string(defaults.quarantine_after));
  log_unset("isolation", isolation_name(defaults.isolation));
  log_unset("log_level", defaults.log_level);
}

HostSettings read_host(const Entry& section, const std::filesystem::path& file, Reader& reader) {
  HostSettings host;
  if (!reader.expect_mapping(section.value, section.value_mark, "section 'host'", kHostKeys)) {
    return host;
  }
  const Scope scope{"section 'host'"};
  const std::vector<Entry> entries = reader.entries(section.value, scope, kHostKeys);
  SourceMark arbiter_mark;
  for (const Entry& entry : entries) {
    if (entry.key == "plugin_path") {
      if (const auto text = reader.read_text(entry, scope)) {
        host.plugin_path = resolve_path(*text, file);
      }
    } else if (entry.key == "schedule") {
      if (const auto name = reader.read_choice(entry, scope, kScheduleNames)) {
        host.schedule = schedule_from_name(*name).value_or(ScheduleKind::adaptive);
      }
    } else if (entry.key == "arbiter") {
      if (const auto name = reader.read_choice(entry, scope, kArbiterNames)) {
        host.arbiter = *name == "calibrated" ? ArbiterKind::calibrated
                       : *name == "fused"    ? ArbiterKind::fused
                                             : ArbiterKind::most_confident;
        arbiter_mark = entry.value_mark;
      }
    } else if (entry.key == "calibration") {
      if (const auto text = reader.read_text(entry, scope)) {
        host.calibration = resolve_path(*text, file);
        host.calibration_mark = entry.value_mark;
      }
    } else if (entry.key == "hysteresis") {
      host.hysteresis = reader.read_number(entry, scope, 0.0, 1.0).value_or(host.hysteresis);
    } else if (entry.key == "threads") {
      host.threads = reader.read_int(entry, scope, 1, kMaxThreads).value_or(host.threads);
    } else if (entry.key == "opencv_threads") {
      host.opencv_threads =
          reader.read_int(entry, scope, 0, kMaxThreads).value_or(host.opencv_threads);
    } else if (entry.key == "quarantine_after") {
      host.quarantine_after =
          reader.read_int(entry, scope, 1, kMaxQuarantineAfter).value_or(host.quarantine_after);
    } else if (entry.key == "isolation") {
      if (const auto name = reader.read_choice(entry, scope, kIsolationNames)) {
        host.isolation = *name == "process" ? IsolationKind::process : IsolationKind::in_process;
      }
    } else if (entry.key == "log_level") {
      host.log_level = reader.read_choice(entry, scope, kLogLevels).value_or(host.log_level);
    }
  }
  if (host.arbiter != ArbiterKind::most_confident && !host.calibration.has_value()) {
    reader.error(arbiter_mark, std::string("arbiter '") + arbiter_name(host.arbiter) +
                                   "' needs 'calibration: FILE' in section 'host' (write the file "
                                   "with `monocle calibrate-confidence`), or use 'most_confident'");
  }
  log_host_defaults(entries);
  return host;
}

void read_period(const Entry& period, const std::string& agent_id, AgentSettings& agent,
                 Reader& reader) {
  const std::string name = "'period' of agent " + in_quotes(agent_id);
  if (!reader.expect_mapping(period.value, period.value_mark, name, kPeriodKeys)) return;
  const Scope scope{name};
  bool all_valid = true;
  for (const Entry& entry : reader.entries(period.value, scope, kPeriodKeys)) {
    const std::optional<int> frames = reader.read_int(entry, scope, 1, kMaxPeriod);
    all_valid = all_valid && frames.has_value();
    if (!frames) continue;
    (entry.key == "min" ? agent.min_period : agent.max_period) = *frames;
  }
  // Checked against the defaults too: {min: 20} alone contradicts max 10.
  if (all_valid && agent.min_period > agent.max_period) {
    reader.error(period.value_mark, name + " has min " + std::to_string(agent.min_period) +
                                        " greater than max " + std::to_string(agent.max_period) +
                                        "; need 1 <= min <= max <= " + std::to_string(kMaxPeriod));
  }
}

void read_restart(const Entry& restart, const std::string& agent_id, AgentSettings& agent,
                  Reader& reader) {
  const std::string name = "'restart' of agent " + in_quotes(agent_id);
  if (!reader.expect_mapping(restart.value, restart.value_mark, name, kRestartKeys)) return;
  const Scope scope{name};
  for (const Entry& entry : reader.entries(restart.value, scope, kRestartKeys)) {
    if (entry.key == "max") {
      agent.restart.max =
          reader.read_int(entry, scope, 0, kMaxRestarts).value_or(agent.restart.max);
    } else {
      agent.restart.backoff_s =
          reader.read_number(entry, scope, 0.0, kMaxBackoffS).value_or(agent.restart.backoff_s);
    }
  }
}

// The declared type is not known until bind_agents sees the plugin, so keep
// what was written and how it reads.
ParamValue param_as_written(const Entry& entry) {
  ParamValue value;
  value.key = entry.key;
  value.text = entry.value.Scalar();
  if (ontology_yaml::may_be_typed_scalar(entry.value)) {
    if (const auto flag = ontology_text::parse_bool(value.text)) {
      value.type = MONOCLE_PARAM_BOOL;
      value.number = *flag ? 1.0 : 0.0;
      return value;
    }
    if (const auto number = ontology_text::parse_number(value.text)) {
      value.type = MONOCLE_PARAM_DOUBLE;
      value.number = *number;
      return value;
    }
  }
  value.type = MONOCLE_PARAM_CHOICE;
  return value;
}

void read_params(const Entry& params, const std::string& agent_id, AgentSettings& agent,
                 Reader& reader) {
  const std::string name = "'params' of agent " + in_quotes(agent_id);
  if (!reader.expect_mapping(params.value, params.value_mark, name, {})) return;
  for (const Entry& entry : reader.entries(params.value, Scope{name})) {
    const std::string subject =
        "parameter " + in_quotes(entry.key) + " of agent " + in_quotes(agent_id);
    if (entry.value.IsNull()) {
      reader.error(entry.value_mark,
                   subject + " has no value; give one, or remove the line to use the default");
      continue;
    }
    if (!entry.value.IsScalar()) {
      reader.error(entry.value_mark, subject + " must be a single value (a number, true/false " +
                                         "or a name), got " + ontology_yaml::describe(entry.value));
      continue;
    }
    agent.given_params[entry.key] = param_as_written(entry);
    agent.param_marks[entry.key] = entry.key_mark;
    agent.param_value_marks[entry.key] = entry.value_mark;
  }
}

AgentSettings read_agent(const Entry& listed, Reader& reader) {
  AgentSettings agent;
  agent.id = listed.key;
  agent.mark = listed.key_mark;
  if (!ontology_text::is_identifier(agent.id)) {
    reader.error(listed.key_mark, "agent id " + in_quotes(agent.id) +
                                      " is not valid; agent ids use only lowercase letters, "
                                      "digits and '_'");
  }
  const std::string name = "agent " + in_quotes(agent.id);
  if (!reader.expect_mapping(listed.value, listed.value_mark, name, kAgentKeys)) return agent;
  const Scope scope{name};
  for (const Entry& entry : reader.entries(listed.value, scope, kAgentKeys)) {
    if (entry.key == "enabled") {
      agent.enabled = reader.read_bool(entry, scope).value_or(agent.enabled);
    } else if (entry.key == "weight") {
      agent.weight = reader.read_number(entry, scope, 0.0, kMaxWeight).value_or(agent.weight);
    } else if (entry.key == "period") {
      read_period(entry, agent.id, agent, reader);
    } else if (entry.key == "isolation") {
      if (const auto kind = reader.read_choice(entry, scope, kIsolationNames)) {
        agent.isolation = *kind == "process" ? IsolationKind::process : IsolationKind::in_process;
        agent.isolation_given = true;
      }
    } else if (entry.key == "restart") {
      read_restart(entry, agent.id, agent, reader);
    } else if (entry.key == "memory_limit_mb") {
      agent.memory_limit_mb = reader.read_int(entry, scope, kMinMemoryLimitMb, kMaxMemoryLimitMb)
                                  .value_or(agent.memory_limit_mb);
    } else if (entry.key == "params") {
      read_params(entry, agent.id, agent, reader);
    } else if (entry.key == "plugin") {
      if (const auto text = reader.read_text(entry, scope)) {
        agent.plugin_file = resolve_path(*text, reader.file());
      }
    }
  }
  return agent;
}

std::vector<AgentSettings> read_agents(const Entry& section, Reader& reader) {
  std::vector<AgentSettings> agents;
  if (!section.value.IsMap() && !section.value.IsNull()) {
    reader.error(section.value_mark,
                 "'agents' must be a mapping from agent id to its settings; got " +
                     ontology_yaml::describe(section.value));
    return agents;
  }
  for (const Entry& listed : reader.entries(section.value, Scope{"'agents'"})) {
    agents.push_back(read_agent(listed, reader));
  }
  if (agents.empty() && !reader.has_errors()) {
    reader.error(section.key_mark,
                 "'agents' lists no agent; add at least one, e.g. 'optical_flow: {}'");
  }
  return agents;
}

void read_version(const Entry& entry, Reader& reader) {
  const bool is_current = ontology_yaml::may_be_typed_scalar(entry.value) &&
                          ontology_text::parse_integer(entry.value.Scalar()) == kFormatVersion;
  if (!is_current) {
    reader.error(entry.value_mark, "'version' must be " + std::to_string(kFormatVersion) +
                                       " (the only ontology format this host reads), got " +
                                       ontology_yaml::describe(entry.value));
  }
}

Ontology read_document(const YAML::Node& root, const std::filesystem::path& file) {
  Reader reader(file);
  Ontology ontology;
  ontology.file = file;
  if (root.IsNull()) {
    reader.error({}, "the ontology file is empty; it needs at least 'version: 1' and 'agents'");
  } else if (!root.IsMap()) {
    reader.error(ontology_yaml::to_source_mark(root.Mark()),
                 "an ontology must be a mapping with keys " + ontology_text::join(kTopLevelKeys) +
                     "; got " + ontology_yaml::describe(root));
  } else {
    const SourceMark start = ontology_yaml::to_source_mark(root.Mark());
    const std::vector<Entry> entries = reader.entries(root, Scope{}, kTopLevelKeys);
    const auto find = [&](std::string_view key) {
      return std::find_if(entries.begin(), entries.end(),
                          [&](const Entry& entry) { return entry.key == key; });
    };
    if (const auto version = find("version"); version != entries.end()) {
      read_version(*version, reader);
    } else {
      reader.error(start, "missing required key 'version'; add 'version: 1'");
    }
    if (const auto host = find("host"); host != entries.end()) {
      ontology.host = read_host(*host, file, reader);
    } else {
      log_host_defaults({});
    }
    if (const auto camera = find("camera"); camera != entries.end()) {
      ontology.camera = ontology_geometry::read_camera(*camera, reader);
    }
    if (const auto danger = find("danger"); danger != entries.end()) {
      ontology.danger = ontology_geometry::read_danger(*danger, ontology.danger, reader);
    }
    if (const auto agents = find("agents"); agents != entries.end()) {
      ontology.agents = read_agents(*agents, reader);
      for (AgentSettings& agent : ontology.agents) {
        if (!agent.isolation_given) agent.isolation = ontology.host.isolation;
      }
    } else {
      reader.error(start,
                   "missing required key 'agents'; list the agents to run, "
                   "e.g. 'agents: {optical_flow: {}}'");
    }
  }
  if (reader.has_errors()) {
    if (root.IsMap()) throw OntologyError(reader.take_diagnostics(), std::move(ontology));
    throw InputError(reader.take_diagnostics());
  }
  return ontology;
}

}  // namespace

Ontology parse_ontology(const std::string& text, const std::filesystem::path& file) {
  ontology_yaml::check_document_shape(text, file, "an ontology");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw InputError({Diagnostic{file, ontology_yaml::to_source_mark(error.mark),
                                 "YAML syntax error: " + error.msg}});
  }
  return read_document(root, file);
}

Ontology load_ontology(const std::filesystem::path& file) {
  Ontology ontology =
      parse_ontology(read_input_file(file, "ontology", "--config", kMaxConfigBytes), file);
  spdlog::info("ontology: read {} ({} agents, {} enabled)", file.string(), ontology.agents.size(),
               ontology.enabled_agents().size());
  return ontology;
}

CameraFile load_camera_file(const std::filesystem::path& file, std::string_view given_by) {
  return parse_camera_file(read_input_file(file, "camera", given_by, kMaxConfigBytes), file);
}

CameraFile parse_camera_file(const std::string& text, const std::filesystem::path& file) {
  ontology_yaml::check_document_shape(text, file, "a camera");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw InputError({Diagnostic{file, ontology_yaml::to_source_mark(error.mark),
                                 "YAML syntax error: " + error.msg}});
  }
  Reader reader(file);
  CameraFile camera_file;
  if (!root.IsMap()) {
    reader.error(ontology_yaml::to_source_mark(root.Mark()),
                 "a camera file must be a mapping with keys 'camera' and/or 'danger'; got " +
                     ontology_yaml::describe(root));
  } else {
    constexpr std::array<std::string_view, 2> kKeys{"camera", "danger"};
    for (const Entry& entry : reader.entries(root, Scope{}, kKeys)) {
      if (entry.key == "camera") {
        camera_file.camera = ontology_geometry::read_camera(entry, reader);
      } else {
        // A sidecar states the rule its labels use: without a ttc_s key they
        // have no TTC rule.
        camera_file.danger = ontology_geometry::read_danger(
            entry, DangerSettings{.distance_m = 1.0, .ttc_s = 0.0}, reader);
      }
    }
  }
  if (reader.has_errors()) throw InputError(reader.take_diagnostics());
  return camera_file;
}

}  // namespace monocle
