// The ontology's isolation keys (docs/ontology.md): host.isolation as the
// default, each agent's own isolation, restart {max, backoff_s} and
// memory_limit_mb, with the strict reader's errors at file:line:column.
#include "monocle/ontology/ontology_parse.hpp"

#include <gtest/gtest.h>

#include <string>

namespace monocle {
namespace {

std::string parse_errors(const std::string& text) {
  try {
    (void)parse_ontology(text, "onto.yaml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(OntologyIsolation, DefaultsAreInProcessWithThreeRestarts) {
  const Ontology ontology = parse_ontology("version: 1\nagents: {a: {}}\n", "onto.yaml");
  EXPECT_EQ(ontology.host.isolation, IsolationKind::in_process);
  ASSERT_EQ(ontology.agents.size(), 1U);
  EXPECT_EQ(ontology.agents[0].isolation, IsolationKind::in_process);
  EXPECT_EQ(ontology.agents[0].restart.max, 3);
  EXPECT_DOUBLE_EQ(ontology.agents[0].restart.backoff_s, 0.5);
  EXPECT_EQ(ontology.agents[0].memory_limit_mb, 4096);
}

TEST(OntologyIsolation, HostDefaultAppliesUnlessTheAgentSaysOtherwise) {
  const Ontology ontology = parse_ontology(R"(version: 1
host:
  isolation: process
agents:
  a: {}
  b: {isolation: in_process}
  c:
    isolation: process
    restart: {max: 0, backoff_s: 2.5}
    memory_limit_mb: 256
)",
                                           "onto.yaml");
  EXPECT_EQ(ontology.host.isolation, IsolationKind::process);
  ASSERT_EQ(ontology.agents.size(), 3U);
  EXPECT_EQ(ontology.agents[0].isolation, IsolationKind::process);
  EXPECT_EQ(ontology.agents[1].isolation, IsolationKind::in_process);
  EXPECT_EQ(ontology.agents[2].isolation, IsolationKind::process);
  EXPECT_EQ(ontology.agents[2].restart.max, 0);
  EXPECT_DOUBLE_EQ(ontology.agents[2].restart.backoff_s, 2.5);
  EXPECT_EQ(ontology.agents[2].memory_limit_mb, 256);
  // Only c's restart changed.
  EXPECT_EQ(ontology.agents[0].restart.max, 3);
}

TEST(OntologyIsolation, AnAgentCanLeaveTheHostsProcessAlone) {
  const Ontology ontology =
      parse_ontology("version: 1\nagents:\n  a: {isolation: process}\n  b: {}\n", "onto.yaml");
  EXPECT_EQ(ontology.agents[0].isolation, IsolationKind::process);
  EXPECT_EQ(ontology.agents[1].isolation, IsolationKind::in_process);
}

TEST(OntologyIsolation, BadValuesAreNamedWithLineAndColumn) {
  EXPECT_EQ(parse_errors("version: 1\nhost: {isolation: sandbox}\nagents: {a: {}}\n"),
            "onto.yaml:2:19: error: 'isolation' in section 'host' must be one of: in_process, "
            "process; got 'sandbox'");
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {isolation: thread}\n"),
            "onto.yaml:3:18: error: 'isolation' in agent 'a' must be one of: in_process, "
            "process; got 'thread'");
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {restart: {max: -1}}\n"),
            "onto.yaml:3:22: error: 'max' in 'restart' of agent 'a' must be an integer in "
            "0..100, got -1");
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {restart: {backoff_s: fast}}\n"),
            "onto.yaml:3:28: error: 'backoff_s' in 'restart' of agent 'a' must be a number in "
            "0..60, got 'fast'");
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {restart: {tries: 2}}\n"),
            "onto.yaml:3:17: error: unknown key 'tries' in 'restart' of agent 'a'; valid keys: "
            "max, backoff_s");
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {restart: 3}\n"),
            "onto.yaml:3:16: error: 'restart' of agent 'a' must be a mapping with keys max, "
            "backoff_s; got 3");
  EXPECT_EQ(parse_errors("version: 1\nagents:\n  a: {memory_limit_mb: 1}\n"),
            "onto.yaml:3:24: error: 'memory_limit_mb' in agent 'a' must be an integer in "
            "16..1048576, got 1");
}

}  // namespace
}  // namespace monocle
