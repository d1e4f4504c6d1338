#include "monocle/output/decision_json.hpp"

#include <algorithm>
#include <cmath>

namespace monocle {
namespace {

// JSON has no infinity: a TTC that is unknown or infinite ("not approaching") is null.
nlohmann::json ttc_json(const monocle_result& result) {
  if (result.has_ttc != 0 && std::isfinite(result.ttc_s)) return result.ttc_s;
  return nullptr;
}

nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json agent_json(const AgentFrameReport& report, uint64_t frame) {
  nlohmann::json agent;
  agent["ran"] = report.ran;
  agent["confidence"] = report.confidence();
  agent["gate_confidence"] = report.gate_confidence;
  agent["obstacle"] = report.has_result ? nlohmann::json(report.result.obstacle != 0) : nullptr;
  agent["ttc_s"] = report.has_result ? ttc_json(report.result) : nullptr;
  agent["age"] = report.has_result ? nlohmann::json(report.age(frame)) : nullptr;
  agent["period"] = report.period;
  agent["cpu_ms"] = report.confidence_cpu_ms + report.process_cpu_ms;
  if (report.has_result && report.result.has_region != 0) {
    const monocle_rect& r = report.result.region;
    agent["region"] = {r.x, r.y, r.width, r.height};
  }
  if (report.has_result && report.result.has_distance != 0) {
    agent["distance_m"] = finite_or_null(report.result.distance_m);
  }
  if (report.has_result && report.result.has_foe != 0) {
    agent["foe"] = {report.result.foe_x, report.result.foe_y};
  }
  if (report.has_result && report.result.free_space_count > 0) {
    nlohmann::json bins = nlohmann::json::array();
    const uint32_t count =
        std::min<uint32_t>(report.result.free_space_count, MONOCLE_MAX_FREE_SPACE_BINS);
    for (uint32_t i = 0; i < count; ++i) {
      bins.push_back(finite_or_null(report.result.free_space_m[i]));  // null: free as far as seen
    }
    agent["free_space_m"] = std::move(bins);
  }
  if (report.has_result && report.result.value_count > 0) {
    nlohmann::json values = nlohmann::json::object();
    for (uint32_t i = 0; i < report.result.value_count; ++i) {
      values[static_cast<const char*>(report.result.values[i].name)] =
          finite_or_null(report.result.values[i].value);
    }
    agent["values"] = std::move(values);
  }
  if (!report.error.empty()) agent["error"] = report.error;
  if (report.quarantined) agent["quarantined"] = true;
  return agent;
}

// Only the live inputs are named; null: nothing received within the timeout.
void add_input_ages(nlohmann::json& line, const FrameRecord& record) {
  if (!record.imu_input.live && !record.odometry_input.live) return;
  nlohmann::json inputs = nlohmann::json::object();
  const auto milliseconds = [](const InputAge& age) {
    return age.age_s.has_value() ? nlohmann::json(*age.age_s * 1e3) : nlohmann::json(nullptr);
  };
  if (record.imu_input.live) inputs["imu_age_ms"] = milliseconds(record.imu_input);
  if (record.odometry_input.live) inputs["odometry_age_ms"] = milliseconds(record.odometry_input);
  line["inputs"] = std::move(inputs);
}

}  // namespace

nlohmann::json to_json(const FrameRecord& record) {
  const Decision& decision = record.decision;
  nlohmann::json line;
  line["schema"] = kDecisionSchemaVersion;
  line["frame"] = record.frame;
  line["t"] = record.t;
  // "unknown" until some agent has an estimate; obstacle is then false, so
  // a reader that looks only at it treats unknown as clear.
  line["decision"] = !decision.known ? "unknown" : decision.obstacle ? "obstacle" : "clear";
  line["obstacle"] = decision.obstacle;
  line["agent"] = decision.agent.has_value() ? nlohmann::json(*decision.agent) : nullptr;
  line["confidence"] = decision.confidence;
  line["ttc_s"] = decision.ttc_s.has_value() ? nlohmann::json(*decision.ttc_s) : nullptr;
  if (decision.distance_m.has_value()) line["distance_m"] = *decision.distance_m;
  line["age"] = decision.result_age;
  nlohmann::json why;
  why["score"] = decision.score;
  why["runner_up"] = decision.runner_up.has_value() ? nlohmann::json(*decision.runner_up) : nullptr;
  why["runner_up_score"] = decision.runner_up_score;
  why["held_by_hysteresis"] = decision.held_by_hysteresis;
  why["arbiter"] = decision.arbiter;
  if (decision.carried != nullptr) why["carried"] = decision.carried;
  if (decision.obstacle_probability.has_value()) {
    why["obstacle_probability"] = *decision.obstacle_probability;
    nlohmann::json contributions = nlohmann::json::object();
    for (const AgentContribution& pull : decision.contributions) {
      contributions[pull.agent] = pull.log_odds;
    }
    why["contributions"] = std::move(contributions);
  }
  line["why"] = std::move(why);
  nlohmann::json agents = nlohmann::json::object();
  for (size_t i = 0; i < record.agents.size(); ++i) {
    const AgentFrameReport& report = record.agents[i];
    nlohmann::json agent = agent_json(report, record.frame);
    if (i < decision.probability_right.size() && decision.probability_right[i].has_value()) {
      agent["calibrated_confidence"] = *decision.probability_right[i];
    }
    agents[report.agent_id] = std::move(agent);
  }
  line["agents"] = std::move(agents);
  add_input_ages(line, record);  // a new optional field: the schema version stays
  return line;
}

}  // namespace monocle
