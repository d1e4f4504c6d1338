// What happened to each agent on one frame, and what the host decided.
#ifndef MONOCLE_CORE_FRAME_REPORT_HPP
#define MONOCLE_CORE_FRAME_REPORT_HPP

#include <monocle/agent_abi.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

class AgentInstance;

struct AgentFrameReport {
  const AgentInstance* agent = nullptr;
  bool evaluated = false;        // evaluate_confidence() ran and succeeded this frame
  float gate_confidence = 0.0F;  // its answer (the scene judgement)
  bool ran = false;              // process() ran and succeeded this frame
  bool has_result = false;       // a result exists: fresh, or carried forward
  uint64_t result_frame = 0;     // the frame the result was computed on
  monocle_result result{};       // the latest result
  int period = 1;                // frames between full estimations at this moment
  double confidence_cpu_ms = 0.0;
  double process_cpu_ms = 0.0;
  std::string error;  // this frame's failure, if any
  bool quarantined = false;

  [[nodiscard]] uint64_t age(uint64_t frame) const noexcept { return frame - result_frame; }
  // The confidence the arbiter uses: the fresh result's when it ran, otherwise
  // this frame's scene judgement (a carried result is only as good as the
  // agent's current view of the scene).
  [[nodiscard]] float confidence() const noexcept {
    return ran ? result.confidence : gate_confidence;
  }
};

struct Decision {
  bool obstacle = false;
  std::optional<std::string> agent;  // whose result was taken
  float confidence = 0.0F;           // that agent's confidence
  double score = 0.0;                // confidence x weight
  std::optional<double> ttc_s;       // finite TTC from the chosen agent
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
