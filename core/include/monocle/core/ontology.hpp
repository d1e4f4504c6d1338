// The ontology: the YAML file that says which agents run, with which weights,
// execution periods and parameters, and how the host behaves. Parsed once into
// typed structs and validated strictly (see docs/ontology.md).
#ifndef MONOCLE_CORE_ONTOLOGY_HPP
#define MONOCLE_CORE_ONTOLOGY_HPP

#include "agent_schema.hpp"
#include "diagnostics.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace monocle {

enum class ScheduleKind { adaptive, all_threads };
enum class ArbiterKind { most_confident };

struct HostSettings {
  std::optional<std::filesystem::path> plugin_path;  // resolved against the YAML's folder
  ScheduleKind schedule = ScheduleKind::adaptive;
  ArbiterKind arbiter = ArbiterKind::most_confident;
  double hysteresis = 0.05;  // 0..1: margin a challenger needs to take over
  int threads = 2;           // worker threads for agents, 1..64
  int quarantine_after = 5;  // consecutive failures before an agent is quarantined
  std::string log_level = "info";
};

struct ParamValue {
  std::string key;
  monocle_param_type type = MONOCLE_PARAM_DOUBLE;
  double number = 0.0;  // BOOL (0 or 1), INT, DOUBLE
  // CHOICE: the chosen text. In AgentSettings::given_params (before binding,
  // when the declared type is not known yet) every value keeps the scalar as
  // written, and `type` says how it reads: BOOL for true/false, DOUBLE for a
  // plain number, CHOICE for anything else (including quoted numbers).
  std::string text;
  bool defaulted = false;  // true when the YAML did not set it
};

struct AgentSettings {
  std::string id;
  bool enabled = true;
  double weight = 1.0;             // >= 0; multiplies confidence in the arbiter
  int min_period = 1;              // full estimation at least every max_period frames,
  int max_period = 10;             // at most every min_period frames (1 = every frame)
  std::vector<ParamValue> params;  // after bind_agents: one per declared param, in order
  SourceMark mark;                 // where the agent's entry starts in the YAML
  std::map<std::string, SourceMark> param_marks;        // where each given param was (its key)
  std::map<std::string, SourceMark> param_value_marks;  // where each given param's value was
  std::map<std::string, ParamValue> given_params;       // as read, before binding
};

struct Ontology {
  std::filesystem::path file;
  HostSettings host;
  std::vector<AgentSettings> agents;  // in file order

  [[nodiscard]] std::vector<const AgentSettings*> enabled_agents() const;
  // The agent listed under `id`, or nullptr.
  [[nodiscard]] const AgentSettings* find_agent(std::string_view id) const;
};

// Thrown by load_ontology/parse_ontology when the file is a YAML mapping
// but has structural errors: carries what could be read, so the caller can
// still check the agents' parameters against their plugins and report those
// problems together with the structural ones, all at once.
class OntologyError : public InputError {
 public:
  OntologyError(Diagnostics diagnostics, Ontology partial)
      : InputError(std::move(diagnostics)), partial_(std::move(partial)) {}
  [[nodiscard]] const Ontology& partial() const noexcept { return partial_; }

 private:
  Ontology partial_;
};

// Parses and validates the file's structure (keys, types, ranges) without
// knowing any plugin. Throws InputError listing every problem found
// (OntologyError when part of the file could be read).
Ontology load_ontology(const std::filesystem::path& file);

// Same, from text (for tests); `file` names it in diagnostics.
Ontology parse_ontology(const std::string& text, const std::filesystem::path& file);

// Checks the enabled agents against the plugins found: agent ids that no
// plugin provides, parameters an agent does not declare, wrong types and
// ranges; then fills every declared parameter, logging the defaults applied.
// Throws InputError listing every problem found.
void bind_agents(Ontology& ontology, const std::vector<AgentSchema>& schemas);

}  // namespace monocle

#endif
