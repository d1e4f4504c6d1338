// What the host decided on one frame, and the record of that frame: the
// decision with every agent's report beside it.
#ifndef MONOCLE_DECIDE_DECISION_HPP
#define MONOCLE_DECIDE_DECISION_HPP

#include "monocle/agent/agent_report.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

struct Decision {
  bool known = false;                // false: no agent has an estimate yet ("unknown")
  bool obstacle = false;             // false when unknown
  std::optional<std::string> agent;  // whose result was taken
  float confidence = 0.0F;           // that agent's confidence
  double score = 0.0;                // confidence x weight
  std::optional<double> ttc_s;       // finite TTC from the chosen agent
  std::optional<double> distance_m;  // its distance to the nearest obstacle on the path
  std::optional<std::string> runner_up;
  double runner_up_score = 0.0;
  bool held_by_hysteresis = false;  // the leader kept its place within the margin
  uint64_t result_age = 0;          // frames since the chosen result was computed
};

struct FrameRecord {
  uint64_t frame = 0;
  double t = 0.0;
  Decision decision;
  std::vector<AgentFrameReport> agents;  // one per active agent, in ontology order
};

}  // namespace monocle

#endif
