// Checking a confidence calibration against the plugins it will be applied to.
#include "monocle/ontology/ontology_bind.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>

namespace monocle {
namespace {

const AgentSchema* schema_of(const std::vector<AgentSchema>& schemas, std::string_view id) {
  const auto it = std::find_if(schemas.begin(), schemas.end(),
                               [&](const AgentSchema& schema) { return schema.id == id; });
  return it == schemas.end() ? nullptr : &*it;
}

}  // namespace

void bind_calibration(Ontology& ontology, const std::vector<AgentSchema>& schemas,
                      const std::vector<std::string>& active_ids) {
  if (!ontology.host.calibration.has_value()) return;
  const std::string given_by =
      fmt::format("'calibration' in section 'host' of {}:{}", ontology.file.string(),
                  ontology.host.calibration_mark.line);
  ConfidenceCalibration calibration =
      load_confidence_calibration(*ontology.host.calibration, given_by);
  const std::string file = calibration.file.string();
  std::erase_if(calibration.agents, [&](const AgentCalibration& entry) {
    const AgentSchema* schema = schema_of(schemas, entry.agent_id);
    if (schema == nullptr) {
      spdlog::info("calibration: {}:{}: agent '{}' has no plugin here; its entry is unused", file,
                   entry.mark.line, entry.agent_id);
      return false;
    }
    if (schema->version != entry.version) {
      spdlog::warn(
          "calibration: {}:{}: agent '{}' was calibrated for version {}, but its plugin is version "
          "{}: its confidence is used as stated. Run monocle calibrate-confidence again ({})",
          file, entry.mark.line, entry.agent_id, entry.version, schema->version,
          calibration.command.empty() ? "see docs/calibration.md" : calibration.command);
      return true;
    }
    return false;
  });
  if (ontology.host.arbiter != ArbiterKind::most_confident) {
    for (const std::string& id : active_ids) {
      if (calibration.find(id) != nullptr) continue;
      const AgentSchema* schema = schema_of(schemas, id);
      spdlog::warn(
          "calibration: {} has no entry for agent '{}' (version {}): the {} arbiter takes its "
          "confidence as stated",
          file, id, schema != nullptr ? schema->version : "?", arbiter_name(ontology.host.arbiter));
    }
  }
  spdlog::info("calibration: read {} ({} agent(s), fitted on {} clip(s))", file,
               calibration.agents.size(), calibration.fitted_on.size());
  ontology.calibration = std::move(calibration);
}

}  // namespace monocle
