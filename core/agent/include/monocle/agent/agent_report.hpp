// What happened to one agent on one frame: the scheduler fills it, the
// arbiter reads it, the decision writer prints it. It names the agent and
// carries its weight, so readers need nothing of the live agent itself.
#ifndef MONOCLE_AGENT_AGENT_REPORT_HPP
#define MONOCLE_AGENT_AGENT_REPORT_HPP

#include <monocle/agent_abi.h>

#include <algorithm>
#include <cstdint>
#include <string>

namespace monocle {

struct AgentFrameReport {
  std::string agent_id;          // the agent the report is about
  double weight = 1.0;           // its ontology weight (multiplies confidence in the arbiter)
  bool evaluated = false;        // evaluate_confidence() ran and succeeded this frame
  float gate_confidence = 0.0F;  // its answer (the scene judgement)
  bool ran = false;              // process() ran and succeeded this frame
  bool has_result = false;       // a result exists: fresh, or carried forward
  uint64_t result_frame = 0;     // the frame the result was computed on
  double result_t = 0.0;         // that frame's time, seconds
  float result_gate_confidence = 0.0F;  // the scene judgement on that frame
  monocle_result result{};              // the latest result
  int period = 1;                       // frames between full estimations at this moment
  double confidence_cpu_ms = 0.0;
  double process_cpu_ms = 0.0;
  double process_wall_ms = 0.0;  // process()'s wall time this frame, 0 when it did not run
  std::string error;             // this frame's failure, if any
  bool quarantined = false;

  [[nodiscard]] uint64_t age(uint64_t frame) const noexcept { return frame - result_frame; }
  // The confidence the arbiter uses: the fresh result's when it ran. A
  // carried result is only as good as the agent's current view of the scene,
  // and no better than the estimate said when it was computed: the lower of
  // the two. (The scene judgement alone made a carried optical-flow answer
  // count almost twice what the same answer counts fresh: 0.95 against
  // about 0.5; docs/performance.md, "Agreement with all-threads".)
  [[nodiscard]] float confidence() const noexcept {
    return ran ? result.confidence : std::min(result.confidence, gate_confidence);
  }
};

}  // namespace monocle

#endif
