// The ontology loader: valid files land in the right structs; every kind of
// mistake is reported with its exact message and 1-based line:column, all at
// once; bind_agents checks parameters against hand-built plugin schemas.
#include "monocle/ontology/ontology_bind.hpp"
#include "monocle/ontology/ontology_parse.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <memory>
#include <sstream>
#include <string>

namespace monocle {
namespace {

const std::filesystem::path kFixtures =
    std::filesystem::path(MONOCLE_SOURCE_DIR) / "tests" / "data" / "ontology";

// What parse_ontology reports for `text` named onto.yaml, or "no error".
std::string parse_errors(const std::string& text) {
  try {
    (void)parse_ontology(text, "onto.yaml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

// What bind_agents reports for `text` against `schemas`, or "no error".
std::string bind_errors(const std::string& text, const std::vector<AgentSchema>& schemas) {
  Ontology ontology = parse_ontology(text, "onto.yaml");
  try {
    bind_agents(ontology, schemas);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

ParamSpec number_param(std::string key, double fallback, double min, double max,
                       std::string unit = {}) {
  ParamSpec spec;
  spec.key = std::move(key);
  spec.type = MONOCLE_PARAM_DOUBLE;
  spec.default_number = fallback;
  spec.min = min;
  spec.max = max;
  spec.unit = std::move(unit);
  return spec;
}

ParamSpec int_param(std::string key, double fallback, double min, double max) {
  ParamSpec spec = number_param(std::move(key), fallback, min, max);
  spec.type = MONOCLE_PARAM_INT;
  return spec;
}

ParamSpec bool_param(std::string key, bool fallback) {
  ParamSpec spec = number_param(std::move(key), fallback ? 1.0 : 0.0, 0.0, 1.0);
  spec.type = MONOCLE_PARAM_BOOL;
  return spec;
}

ParamSpec choice_param(std::string key, std::string fallback, std::vector<std::string> choices) {
  ParamSpec spec;
  spec.key = std::move(key);
  spec.type = MONOCLE_PARAM_CHOICE;
  spec.default_text = std::move(fallback);
  spec.choices = std::move(choices);
  return spec;
}

AgentSchema schema(std::string id, std::vector<ParamSpec> params = {}) {
  AgentSchema result;
  result.id = std::move(id);
  result.name = result.id;
  result.library = "lib" + result.id + ".so";
  result.params = std::move(params);
  return result;
}

// An appearance-variation-like agent with one parameter of each type.
AgentSchema appearance_schema() {
  return schema(
      "appearance_variation",
      {number_param("entropy_threshold", 3.5, 0.0, 8.0, "bits"), int_param("window", 5, 1, 31),
       bool_param("equalize", true), choice_param("mode", "fast", {"fast", "accurate"})});
}

// Sends spdlog's default logger into a string for the test's lifetime.
class CapturedLog {
 public:
  CapturedLog() : previous_(spdlog::default_logger()) {
    auto sink = std::make_shared<spdlog::sinks::ostream_sink_st>(text_);
    sink->set_pattern("%l %v");
    auto logger = std::make_shared<spdlog::logger>("captured", sink);
    logger->set_level(spdlog::level::info);
    spdlog::set_default_logger(logger);
  }
  ~CapturedLog() { spdlog::set_default_logger(previous_); }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;
  CapturedLog(CapturedLog&&) = delete;
  CapturedLog& operator=(CapturedLog&&) = delete;

  [[nodiscard]] std::string text() const { return text_.str(); }

 private:
  std::shared_ptr<spdlog::logger> previous_;
  std::ostringstream text_;
};

// ---------------------------------------------------------------- valid files

TEST(OntologyParse, CompleteFileLandsInTheRightFields) {
  const std::filesystem::path file = kFixtures / "complete.yaml";
  const Ontology ontology = load_ontology(file);

  EXPECT_EQ(ontology.file, file);
  ASSERT_TRUE(ontology.host.plugin_path.has_value());
  EXPECT_EQ(*ontology.host.plugin_path, (kFixtures / "../plugins-here").lexically_normal());
  EXPECT_EQ(ontology.host.schedule, ScheduleKind::all_threads);
  EXPECT_EQ(ontology.host.arbiter, ArbiterKind::most_confident);
  EXPECT_DOUBLE_EQ(ontology.host.hysteresis, 0.2);
  EXPECT_EQ(ontology.host.threads, 4);
  EXPECT_EQ(ontology.host.quarantine_after, 7);
  EXPECT_EQ(ontology.host.log_level, "debug");

  ASSERT_EQ(ontology.agents.size(), 3U);
  const AgentSettings& flow = ontology.agents[0];
  EXPECT_EQ(flow.id, "optical_flow");
  EXPECT_TRUE(flow.enabled);
  EXPECT_DOUBLE_EQ(flow.weight, 1.5);
  EXPECT_EQ(flow.min_period, 2);
  EXPECT_EQ(flow.max_period, 8);
  EXPECT_EQ(flow.mark.line, 12);
  EXPECT_EQ(flow.mark.column, 3);
  EXPECT_TRUE(flow.params.empty()) << "params are only filled by bind_agents";
  ASSERT_EQ(flow.given_params.size(), 3U);
  EXPECT_EQ(flow.given_params.at("max_corners").type, MONOCLE_PARAM_DOUBLE);
  EXPECT_DOUBLE_EQ(flow.given_params.at("max_corners").number, 200.0);
  EXPECT_EQ(flow.given_params.at("pyramid").type, MONOCLE_PARAM_BOOL);
  EXPECT_DOUBLE_EQ(flow.given_params.at("pyramid").number, 1.0);
  EXPECT_EQ(flow.given_params.at("method").type, MONOCLE_PARAM_CHOICE);
  EXPECT_EQ(flow.given_params.at("method").text, "lucas_kanade");
  EXPECT_EQ(flow.param_marks.at("method").line, 19);
  EXPECT_EQ(flow.param_marks.at("method").column, 7);
  EXPECT_EQ(flow.param_value_marks.at("method").column, 15);

  const AgentSettings& appearance = ontology.agents[1];
  EXPECT_EQ(appearance.id, "appearance_variation");
  EXPECT_FALSE(appearance.enabled);
  EXPECT_DOUBLE_EQ(appearance.weight, 0.0);
  EXPECT_EQ(appearance.min_period, 1);
  EXPECT_EQ(appearance.max_period, 10);
  EXPECT_DOUBLE_EQ(appearance.given_params.at("entropy_threshold").number, 5.25);
  EXPECT_EQ(appearance.given_params.at("label").type, MONOCLE_PARAM_CHOICE)
      << "a quoted number is a string";

  EXPECT_EQ(ontology.agents[2].id, "floor_detection");
  EXPECT_TRUE(ontology.agents[2].enabled);
}

TEST(OntologyParse, MissingHostSectionAndAgentSettingsMeanDefaults) {
  const Ontology ontology = parse_ontology("version: 1\nagents:\n  optical_flow:\n", "onto.yaml");
  const HostSettings defaults;
  EXPECT_FALSE(ontology.host.plugin_path.has_value());
  EXPECT_EQ(ontology.host.schedule, defaults.schedule);
  EXPECT_DOUBLE_EQ(ontology.host.hysteresis, defaults.hysteresis);
  EXPECT_EQ(ontology.host.threads, defaults.threads);
  EXPECT_EQ(ontology.host.quarantine_after, defaults.quarantine_after);
  EXPECT_EQ(ontology.host.log_level, defaults.log_level);
  ASSERT_EQ(ontology.agents.size(), 1U);
  EXPECT_TRUE(ontology.agents[0].enabled);
  EXPECT_DOUBLE_EQ(ontology.agents[0].weight, 1.0);
  EXPECT_EQ(ontology.agents[0].min_period, 1);
  EXPECT_EQ(ontology.agents[0].max_period, 10);
}

TEST(OntologyParse, EnabledAgentsAndFindAgent) {
  const Ontology ontology = parse_ontology(R"(version: 1
agents:
  optical_flow: {enabled: false}
  appearance_variation: {}
  floor_detection: {enabled: true}
)",
                                           "onto.yaml");
  const std::vector<const AgentSettings*> enabled = ontology.enabled_agents();
  ASSERT_EQ(enabled.size(), 2U);
  EXPECT_EQ(enabled[0]->id, "appearance_variation");
  EXPECT_EQ(enabled[1]->id, "floor_detection");
  ASSERT_NE(ontology.find_agent("optical_flow"), nullptr);
  EXPECT_FALSE(ontology.find_agent("optical_flow")->enabled);
  EXPECT_EQ(ontology.find_agent("stereo"), nullptr);
}

TEST(OntologyParse, RelativePluginPathResolvesAgainstTheFilesFolder) {
  const std::string text = "version: 1\nhost: {plugin_path: ../lib/plugins}\nagents: {a: {}}\n";
  const Ontology relative = parse_ontology(text, "/opt/monocle/config/onto.yaml");
  EXPECT_EQ(relative.host.plugin_path, std::filesystem::path("/opt/monocle/lib/plugins"));

  const Ontology absolute = parse_ontology(
      "version: 1\nhost: {plugin_path: /usr/lib/monocle}\nagents: {a: {}}\n", "/etc/onto.yaml");
  EXPECT_EQ(absolute.host.plugin_path, std::filesystem::path("/usr/lib/monocle"));
}

TEST(OntologyParse, TheShippedDefaultOntologyParses) {
  const Ontology ontology =
      load_ontology(std::filesystem::path(MONOCLE_SOURCE_DIR) / "config" / "ontology.yaml");
  EXPECT_FALSE(ontology.host.plugin_path.has_value()) << "the host's own plugin folder is used";
  ASSERT_EQ(ontology.agents.size(), 4U);
  for (const char* id : {"optical_flow", "appearance_variation", "floor_detection"}) {
    const AgentSettings* agent = ontology.find_agent(id);
    ASSERT_NE(agent, nullptr) << id;
    EXPECT_TRUE(agent->enabled) << id;
    EXPECT_DOUBLE_EQ(agent->weight, 1.0) << id;
  }
  // The learner is documented there but off: enabled it does not help yet
  // (docs/results.md, "Agents that teach each other").
  const AgentSettings* learner = ontology.find_agent("appearance_distance");
  ASSERT_NE(learner, nullptr);
  EXPECT_FALSE(learner->enabled);
}

TEST(OntologyParse, OpenCvThreadsDefaultsToOneAndZeroMeansOpenCvsOwn) {
  EXPECT_EQ(parse_ontology("version: 1\nagents: {a: {}}\n", "onto.yaml").host.opencv_threads, 1);
  EXPECT_EQ(parse_ontology("version: 1\nhost: {opencv_threads: 0}\nagents: {a: {}}\n", "onto.yaml")
                .host.opencv_threads,
            0);
  EXPECT_EQ(parse_errors("version: 1\nhost: {opencv_threads: 65}\nagents: {a: {}}\n"),
            "onto.yaml:2:24: error: 'opencv_threads' in section 'host' must be an integer in "
            "0..64, got 65");
}

TEST(OntologyParse, LiteralsAreReadStrictly) {
  const Ontology ontology = parse_ontology(
      "version: 1\nhost: {threads: +3}\nagents:\n  a: {enabled: False, weight: 2.5e-1}\n",
      "onto.yaml");
  EXPECT_EQ(ontology.host.threads, 3);
  EXPECT_FALSE(ontology.agents[0].enabled);
  EXPECT_DOUBLE_EQ(ontology.agents[0].weight, 0.25);

  EXPECT_EQ(parse_errors("version: 1\nhost: {threads: 2.0}\nagents: {a: {}}\n"),
            "onto.yaml:2:17: error: 'threads' in section 'host' must be an integer in 1..64, "
            "got 2.0");
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {weight: .nan}\n"),
            "onto.yaml:3:15: error: 'weight' in agent 'a' must be a number in 0..100, "
            "got '.nan'");
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {enabled: \"true\"}\n"),
            "onto.yaml:3:16: error: 'enabled' in agent 'a' must be true or false, "
            "got the quoted string 'true'");
}

// ---------------------------------------------------------- structural errors

TEST(OntologyErrors, UnknownTopLevelKey) {
  EXPECT_EQ(parse_errors("version: 1\nhosts: {}\nagents: {a: {}}\n"),
            "onto.yaml:2:1: error: unknown key 'hosts' at the top level; "
            "valid keys: version, host, camera, danger, agents");
}

TEST(OntologyErrors, UnknownHostKey) {
  EXPECT_EQ(parse_errors("version: 1\nhost:\n  thread: 2\nagents: {a: {}}\n"),
            "onto.yaml:3:3: error: unknown key 'thread' in section 'host'; valid keys: "
            "plugin_path, schedule, arbiter, calibration, hysteresis, threads, opencv_threads, "
            "quarantine_after, isolation, log_level");
}

TEST(OntologyErrors, UnknownAgentKey) {
  EXPECT_EQ(
      parse_errors(R"(version: 1
agents:
  optical_flow:
    wieght: 2
)"),
      "onto.yaml:4:5: error: unknown key 'wieght' in agent 'optical_flow'; "
      "valid keys: enabled, weight, period, isolation, restart, memory_limit_mb, params, plugin");
}

TEST(OntologyErrors, UnknownPeriodKey) {
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a:\n    period: {mn: 1}\n"),
            "onto.yaml:4:14: error: unknown key 'mn' in 'period' of agent 'a'; "
            "valid keys: min, max");
}

TEST(OntologyErrors, WrongTypes) {
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {enabled: yes}\n"),
            "onto.yaml:3:16: error: 'enabled' in agent 'a' must be true or false, got 'yes'");
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {weight: heavy}\n"),
            "onto.yaml:3:15: error: 'weight' in agent 'a' must be a number in 0..100, "
            "got 'heavy'");
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {weight: \"2\"}\n"),
            "onto.yaml:3:15: error: 'weight' in agent 'a' must be a number in 0..100, "
            "got the quoted string '2'");
  EXPECT_EQ(parse_errors("version: 1\nhost: {threads: 2.5}\nagents: {a: {}}\n"),
            "onto.yaml:2:17: error: 'threads' in section 'host' must be an integer in 1..64, "
            "got 2.5");
  EXPECT_EQ(parse_errors("version: 1\nhost: {plugin_path: [a, b]}\nagents: {a: {}}\n"),
            "onto.yaml:2:21: error: 'plugin_path' in section 'host' must be a non-empty "
            "string, got a list");
}

TEST(OntologyErrors, SectionsThatAreNotMappings) {
  EXPECT_EQ(
      parse_errors("version: 1\nhost: fast\nagents: {a: {}}\n"),
      "onto.yaml:2:7: error: section 'host' must be a mapping with keys plugin_path, "
      "schedule, arbiter, calibration, hysteresis, threads, opencv_threads, quarantine_after, "
      "isolation, log_level; got 'fast'");
  EXPECT_EQ(parse_errors("version: 1\nagents: [optical_flow]\n"),
            "onto.yaml:2:9: error: 'agents' must be a mapping from agent id to its settings; "
            "got a list");
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  optical_flow: 5\n"),
            "onto.yaml:3:17: error: agent 'optical_flow' must be a mapping with keys enabled, "
            "weight, period, isolation, restart, memory_limit_mb, params, plugin; got 5");
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {params: [1, 2]}\n"),
            "onto.yaml:3:15: error: 'params' of agent 'a' must be a mapping; got a list");
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {params: {k: [1]}}\n"),
            "onto.yaml:3:19: error: parameter 'k' of agent 'a' must be a single value "
            "(a number, true/false or a name), got a list");
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a:\n    params:\n      k:\n"),
            "onto.yaml:5:7: error: parameter 'k' of agent 'a' has no value; give one, or "
            "remove the line to use the default");
  EXPECT_EQ(parse_errors("- version: 1\n"),
            "onto.yaml:1:1: error: an ontology must be a mapping with keys version, host, "
            "camera, danger, agents; got a list");
  EXPECT_EQ(parse_errors(""),
            "onto.yaml: error: the ontology file is empty; it needs at least 'version: 1' "
            "and 'agents'");
}

TEST(OntologyErrors, OutOfRange) {
  EXPECT_EQ(parse_errors("version: 1\nhost: {hysteresis: 1.5}\nagents: {a: {}}\n"),
            "onto.yaml:2:20: error: 'hysteresis' in section 'host' must be a number in 0..1, "
            "got 1.5");
  EXPECT_EQ(parse_errors("version: 1\nhost: {threads: 65}\nagents: {a: {}}\n"),
            "onto.yaml:2:17: error: 'threads' in section 'host' must be an integer in 1..64, "
            "got 65");
  EXPECT_EQ(parse_errors("version: 1\nhost: {quarantine_after: 0}\nagents: {a: {}}\n"),
            "onto.yaml:2:26: error: 'quarantine_after' in section 'host' must be an integer "
            "in 1..1000, got 0");
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {weight: -1}\n"),
            "onto.yaml:3:15: error: 'weight' in agent 'a' must be a number in 0..100, got -1");
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {period: {max: 1001}}\n"),
            "onto.yaml:3:21: error: 'max' in 'period' of agent 'a' must be an integer in "
            "1..1000, got 1001");
}

TEST(OntologyErrors, PeriodMinAboveMax) {
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {period: {min: 8, max: 4}}\n"),
            "onto.yaml:3:15: error: 'period' of agent 'a' has min 8 greater than max 4; "
            "need 1 <= min <= max <= 1000");
  // Against the default max of 10, too.
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {period: {min: 20}}\n"),
            "onto.yaml:3:15: error: 'period' of agent 'a' has min 20 greater than max 10; "
            "need 1 <= min <= max <= 1000");
}

TEST(OntologyErrors, BadChoice) {
  EXPECT_EQ(parse_errors("version: 1\nhost: {schedule: fast}\nagents: {a: {}}\n"),
            "onto.yaml:2:18: error: 'schedule' in section 'host' must be one of: adaptive, "
            "all-threads, sequential; got 'fast'");
  EXPECT_EQ(parse_errors("version: 1\nhost: {log_level: verbose}\nagents: {a: {}}\n"),
            "onto.yaml:2:19: error: 'log_level' in section 'host' must be one of: trace, "
            "debug, info, warn, error, off; got 'verbose'");
}

TEST(OntologyErrors, DuplicateKeys) {
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a:\n    weight: 1\n    weight: 2\n"),
            "onto.yaml:5:5: error: duplicate key 'weight' in agent 'a'; "
            "first set at line 4, column 5");
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {}\n  a: {}\n"),
            "onto.yaml:4:3: error: duplicate key 'a' in 'agents'; first set at line 3, column 3");
  EXPECT_EQ(parse_errors("version: 1\nversion: 1\nagents: {a: {}}\n"),
            "onto.yaml:2:1: error: duplicate key 'version' at the top level; "
            "first set at line 1, column 1");
}

TEST(OntologyErrors, BadOrMissingVersion) {
  EXPECT_EQ(parse_errors("version: 2\nagents: {a: {}}\n"),
            "onto.yaml:1:10: error: 'version' must be 1 (the only ontology format this host "
            "reads), got 2");
  EXPECT_EQ(parse_errors("agents: {a: {}}\n"),
            "onto.yaml:1:1: error: missing required key 'version'; add 'version: 1'");
}

TEST(OntologyErrors, MissingOrEmptyAgents) {
  EXPECT_EQ(parse_errors("version: 1\n"),
            "onto.yaml:1:1: error: missing required key 'agents'; list the agents to run, "
            "e.g. 'agents: {optical_flow: {}}'");
  EXPECT_EQ(parse_errors("version: 1\nagents: {}\n"),
            "onto.yaml:2:1: error: 'agents' lists no agent; add at least one, "
            "e.g. 'optical_flow: {}'");
}

TEST(OntologyErrors, InvalidAgentId) {
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  Optical-Flow: {}\n"),
            "onto.yaml:3:3: error: agent id 'Optical-Flow' is not valid; agent ids use only "
            "lowercase letters, digits and '_'");
}

TEST(OntologyErrors, YamlSyntaxErrorHasLineAndColumn) {
  const std::filesystem::path file = kFixtures / "syntax_error.yaml";
  try {
    (void)load_ontology(file);
    FAIL() << "a syntax error must be reported";
  } catch (const InputError& error) {
    ASSERT_EQ(error.diagnostics().size(), 1U);
    const Diagnostic& diagnostic = error.diagnostics()[0];
    EXPECT_EQ(diagnostic.file, file);
    EXPECT_EQ(diagnostic.message, "YAML syntax error: end of map flow not found");
    // Where yaml-cpp notices the unclosed '{': at the next mapping it meets.
    EXPECT_EQ(diagnostic.mark.line, 4);
    EXPECT_EQ(diagnostic.mark.column, 18);
  }
}

TEST(OntologyErrors, MissingFileIsNamed) {
  const std::filesystem::path file = kFixtures / "no-such-ontology.yaml";
  try {
    (void)load_ontology(file);
    FAIL() << "a missing file must be reported";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              file.string() + ": error: ontology file not found; check the path given to --config");
  }
}

TEST(OntologyErrors, EveryProblemInAFileIsReportedAtOnce) {
  const std::filesystem::path file = kFixtures / "several_errors.yaml";
  try {
    (void)load_ontology(file);
    FAIL() << "the file has five errors";
  } catch (const InputError& error) {
    const std::string prefix = file.string() + ":";
    EXPECT_EQ(
        std::string(error.what()),
        prefix +
            "4:12: error: 'threads' in section 'host' must be an integer in 1..64, "
            "got 0\n" +
            prefix +
            "5:3: error: unknown key 'schedul' in section 'host'; valid keys: "
            "plugin_path, schedule, arbiter, calibration, hysteresis, threads, opencv_threads, "
            "quarantine_after, isolation, log_level\n" +
            prefix +
            "8:5: error: unknown key 'wieght' in agent 'optical_flow'; valid "
            "keys: enabled, weight, period, isolation, restart, memory_limit_mb, params, plugin\n" +
            prefix +
            "11:14: error: 'enabled' in agent 'appearance_variation' must be "
            "true or false, got 'maybe'\n" +
            prefix +
            "12:5: error: duplicate key 'enabled' in agent "
            "'appearance_variation'; first set at line 11, column 5");
    ASSERT_EQ(error.diagnostics().size(), 5U);
    EXPECT_EQ(error.diagnostics()[2].mark.line, 8);
    EXPECT_EQ(error.diagnostics()[2].mark.column, 5);
  }
}

// ------------------------------------------------------------------ binding

TEST(OntologyBind, FillsEveryDeclaredParamInDeclarationOrder) {
  Ontology ontology = parse_ontology(R"(version: 1
agents:
  appearance_variation:
    params:
      mode: accurate
      equalize: false
      entropy_threshold: 6
)",
                                     "onto.yaml");
  bind_agents(ontology, {appearance_schema()});
  const std::vector<ParamValue>& params = ontology.agents[0].params;
  ASSERT_EQ(params.size(), 4U);

  EXPECT_EQ(params[0].key, "entropy_threshold");
  EXPECT_EQ(params[0].type, MONOCLE_PARAM_DOUBLE);
  EXPECT_DOUBLE_EQ(params[0].number, 6.0);
  EXPECT_FALSE(params[0].defaulted);

  EXPECT_EQ(params[1].key, "window");
  EXPECT_EQ(params[1].type, MONOCLE_PARAM_INT);
  EXPECT_DOUBLE_EQ(params[1].number, 5.0);
  EXPECT_TRUE(params[1].defaulted);

  EXPECT_EQ(params[2].key, "equalize");
  EXPECT_EQ(params[2].type, MONOCLE_PARAM_BOOL);
  EXPECT_DOUBLE_EQ(params[2].number, 0.0);
  EXPECT_FALSE(params[2].defaulted);

  EXPECT_EQ(params[3].key, "mode");
  EXPECT_EQ(params[3].type, MONOCLE_PARAM_CHOICE);
  EXPECT_EQ(params[3].text, "accurate");
  EXPECT_FALSE(params[3].defaulted);
}

TEST(OntologyBind, AppliedDefaultsAreLogged) {
  Ontology ontology =
      parse_ontology("version: 1\nagents:\n  appearance_variation: {}\n", "onto.yaml");
  const CapturedLog log;
  bind_agents(ontology, {appearance_schema()});
  const std::string text = log.text();
  EXPECT_NE(text.find("info ontology: agent 'appearance_variation' parameter "
                      "'entropy_threshold' not set, using default 3.5 (bits)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("parameter 'window' not set, using default 5\n"), std::string::npos) << text;
  EXPECT_NE(text.find("parameter 'equalize' not set, using default true\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("parameter 'mode' not set, using default fast\n"), std::string::npos) << text;
  ASSERT_EQ(ontology.agents[0].params.size(), 4U);
  EXPECT_EQ(ontology.agents[0].params[3].text, "fast");
  for (const ParamValue& value : ontology.agents[0].params) EXPECT_TRUE(value.defaulted);
}

TEST(OntologyBind, UndeclaredParam) {
  const std::string text = R"(version: 1
agents:
  appearance_variation:
    params:
      entropy_treshold: 5
  floor_detection:
    params: {slope: 2}
)";
  EXPECT_EQ(bind_errors(text, {appearance_schema(), schema("floor_detection")}),
            "onto.yaml:5:7: error: agent 'appearance_variation' does not declare parameter "
            "'entropy_treshold'; declared parameters: entropy_threshold, window, equalize, mode\n"
            "onto.yaml:7:14: error: agent 'floor_detection' does not declare parameter "
            "'slope'; it declares no parameters");
}

// Since ABI revision 2 the camera and the danger rule are host sections: an
// old ontology that sets them per agent is told the new key.
TEST(OntologyBind, MovedParamNamesItsNewKey) {
  const std::string text = R"(version: 1
agents:
  optical_flow:
    params: {ttc_threshold_s: 2.0}
  floor_detection:
    params:
      camera_height_m: 0.8
      danger_distance_m: 1.0
)";
  EXPECT_EQ(bind_errors(text, {schema("optical_flow"), schema("floor_detection")}),
            "onto.yaml:4:14: error: parameter 'ttc_threshold_s' of agent 'optical_flow' has "
            "moved: every agent now shares 'danger: {ttc_s: ...}' at the top level "
            "(docs/ontology.md); remove it here\n"
            "onto.yaml:7:7: error: parameter 'camera_height_m' of agent 'floor_detection' has "
            "moved: every agent now shares 'camera: {height_m: ...}' at the top level "
            "(docs/ontology.md); remove it here\n"
            "onto.yaml:8:7: error: parameter 'danger_distance_m' of agent 'floor_detection' has "
            "moved: every agent now shares 'danger: {distance_m: ...}' at the top level "
            "(docs/ontology.md); remove it here");
}

TEST(OntologyBind, ParamOfTheWrongType) {
  const std::string text = R"(version: 1
agents:
  appearance_variation:
    params:
      entropy_threshold: high
      window: 2.5
      equalize: 1
      mode: "2"
)";
  EXPECT_EQ(bind_errors(text, {appearance_schema()}),
            "onto.yaml:5:26: error: parameter 'entropy_threshold' of agent "
            "'appearance_variation' must be a number in 0..8 bits, got 'high'\n"
            "onto.yaml:6:15: error: parameter 'window' of agent 'appearance_variation' must be "
            "an integer in 1..31, got 2.5\n"
            "onto.yaml:7:17: error: parameter 'equalize' of agent 'appearance_variation' must "
            "be true or false, got 1\n"
            "onto.yaml:8:13: error: parameter 'mode' of agent 'appearance_variation' must be "
            "one of: fast, accurate; got the quoted string '2'");
}

TEST(OntologyBind, ParamOutOfRange) {
  const std::string text = R"(version: 1
agents:
  appearance_variation:
    params: {entropy_threshold: 8.5, window: 0}
)";
  EXPECT_EQ(bind_errors(text, {appearance_schema()}),
            "onto.yaml:4:33: error: parameter 'entropy_threshold' of agent "
            "'appearance_variation' must be a number in 0..8 bits, got 8.5\n"
            "onto.yaml:4:46: error: parameter 'window' of agent 'appearance_variation' must be "
            "an integer in 1..31, got 0");
}

TEST(OntologyBind, ParamNotAmongTheChoices) {
  const std::string text =
      "version: 1\nagents:\n  appearance_variation:\n"
      "    params: {mode: slow}\n";
  EXPECT_EQ(bind_errors(text, {appearance_schema()}),
            "onto.yaml:4:20: error: parameter 'mode' of agent 'appearance_variation' must be "
            "one of: fast, accurate; got 'slow'");
}

TEST(OntologyBind, AgentNotFound) {
  const std::string text = "version: 1\nagents:\n  optcal_flow: {}\n  floor_detection: {}\n";
  EXPECT_EQ(bind_errors(text, {schema("optical_flow"), schema("floor_detection")}),
            "onto.yaml:3:3: error: no plugin provides agent 'optcal_flow'; agents found: "
            "floor_detection, optical_flow");
  EXPECT_EQ(bind_errors(text, {}),
            "onto.yaml:3:3: error: no plugin provides agent 'optcal_flow'; no agent plugins "
            "were found\n"
            "onto.yaml:4:3: error: no plugin provides agent 'floor_detection'; no agent plugins "
            "were found");
}

TEST(OntologyBind, DisabledAgentNeedsNoPluginButIsCheckedWhenOneExists) {
  Ontology ontology = parse_ontology(R"(version: 1
agents:
  stereo: {enabled: false, params: {baseline: 0.1}}
  floor_detection: {}
)",
                                     "onto.yaml");
  bind_agents(ontology, {schema("floor_detection")});
  EXPECT_TRUE(ontology.agents[0].params.empty());

  EXPECT_EQ(bind_errors("version: 1\nagents:\n  appearance_variation:\n    enabled: false\n"
                        "    params: {window: 99}\n",
                        {appearance_schema()}),
            "onto.yaml:5:22: error: parameter 'window' of agent 'appearance_variation' must be "
            "an integer in 1..31, got 99");
}

TEST(OntologyBind, RefusedBindingLeavesTheOntologyUnchanged) {
  Ontology ontology = parse_ontology(R"(version: 1
agents:
  appearance_variation: {params: {window: 3}}
  optical_flow: {}
)",
                                     "onto.yaml");
  EXPECT_THROW(bind_agents(ontology, {appearance_schema()}), InputError);
  EXPECT_TRUE(ontology.agents[0].params.empty());
}

TEST(OntologyBind, ErrorsFromSeveralAgentsAreReportedTogetherInFileOrder) {
  const std::string text = R"(version: 1
agents:
  optical_flow: {}
  appearance_variation:
    params: {window: x, colour: red}
  floor_detection: {}
)";
  try {
    Ontology ontology = parse_ontology(text, "onto.yaml");
    bind_agents(ontology, {appearance_schema()});
    FAIL() << "four errors expected";
  } catch (const InputError& error) {
    ASSERT_EQ(error.diagnostics().size(), 4U);
    EXPECT_EQ(error.diagnostics()[0].mark.line, 3);
    EXPECT_EQ(error.diagnostics()[1].mark.line, 5);
    EXPECT_EQ(error.diagnostics()[1].mark.column, 22);
    EXPECT_EQ(error.diagnostics()[1].message,
              "parameter 'window' of agent 'appearance_variation' must be an integer in 1..31, "
              "got 'x'");
    EXPECT_EQ(error.diagnostics()[2].mark.column, 25);
    EXPECT_EQ(error.diagnostics()[2].message,
              "agent 'appearance_variation' does not declare parameter 'colour'; declared "
              "parameters: entropy_threshold, window, equalize, mode");
    EXPECT_EQ(error.diagnostics()[3].mark.line, 6);
  }
}

}  // namespace
}  // namespace monocle
