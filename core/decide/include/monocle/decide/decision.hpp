// What the host decided on one frame, and the record of that frame: the
// decision with every agent's report beside it.
#ifndef MONOCLE_DECIDE_DECISION_HPP
#define MONOCLE_DECIDE_DECISION_HPP

#include "monocle/agent/agent_report.hpp"
#include "monocle/base/input_age.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

// One agent's pull on a fused decision: its weighted log-odds of an obstacle
// (positive towards obstacle, negative towards clear).
struct AgentContribution {
  std::string agent;
  double log_odds = 0.0;
};

struct Decision {
  const char* arbiter = "most_confident";  // the policy that decided (static text)
  bool known = false;                      // false: no agent has an estimate yet ("unknown")
  bool obstacle = false;                   // false when unknown
  std::optional<std::string> agent;  // whose result was taken (fused: the strongest in favour)
  // most_confident: that agent's confidence; calibrated: the probability
  // that its answer is right; fused: the probability of the decided answer.
  float confidence = 0.0F;
  double score = 0.0;           // what the arbiter ranked by (most_confident: confidence x weight)
  std::optional<double> ttc_s;  // finite TTC from the chosen agent
  std::optional<double> distance_m;  // its distance to the nearest obstacle on the path
  // The times (seconds) of the results that gave ttc_s and distance_m, and
  // the closing speed distance_m's result implied (its distance over its
  // finite, positive TTC): the session brings a carried measure up to the
  // decided frame's time with them (measure_age.hpp).
  double ttc_measured_t = 0.0;
  double distance_measured_t = 0.0;
  std::optional<double> distance_closing_mps;
  std::optional<std::string> runner_up;
  double runner_up_score = 0.0;
  bool held_by_hysteresis = false;  // the leader kept its place within the margin
  uint64_t result_age = 0;          // frames since the chosen result was computed
  // Why a carried result (result_age > 0) decided, as `why.carried` says it:
  // "calm" (the urgency rule let it stand), "live" (a live source's agent
  // was still busy: latest frame wins) or what stopped a refresh
  // ("refresh failed", "not refreshable"). Static text; null when fresh.
  const char* carried = nullptr;
  // Per report, in the record's agent order: the calibrated probability that
  // its answer is right; empty (or an empty entry) where no calibration applies.
  std::vector<std::optional<double>> probability_right;
  // fused only: the combined probability of an obstacle and each taking-part
  // agent's contribution to its log-odds.
  std::optional<double> obstacle_probability;
  std::vector<AgentContribution> contributions;
};

struct FrameRecord {
  uint64_t frame = 0;
  double t = 0.0;
  Decision decision;
  std::vector<AgentFrameReport> agents;  // one per active agent, in ontology order
  // The ages of the live --imu / --odometry values this frame took.
  InputAge imu_input;
  InputAge odometry_input;
};

}  // namespace monocle

#endif
