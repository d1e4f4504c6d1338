// One frame's decision as the JSON object a line of the decisions file holds
// (the file itself is written by base/json_lines_writer.hpp).
#ifndef MONOCLE_OUTPUT_DECISION_JSON_HPP
#define MONOCLE_OUTPUT_DECISION_JSON_HPP

#include "monocle/decide/decision.hpp"

#include <nlohmann/json.hpp>

namespace monocle {

// The version every decision line carries as "schema" (docs/output.md,
// docs/schema/decision.schema.json). Raise it when a change could break a
// reader: a field removed, renamed or changing its type or meaning. A new
// optional field keeps it.
inline constexpr int kDecisionSchemaVersion = 2;

// The decision for one frame as the JSON object the JSONL file holds.
nlohmann::json to_json(const FrameRecord& record);

}  // namespace monocle

#endif
