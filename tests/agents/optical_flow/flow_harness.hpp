// Drives an OpticalFlowAgent over a sequence the way the host does:
// evaluate_confidence() on every frame, process() on scheduled frames.
#ifndef MONOCLE_TESTS_AGENTS_OPTICAL_FLOW_FLOW_HARNESS_HPP
#define MONOCLE_TESTS_AGENTS_OPTICAL_FLOW_FLOW_HARNESS_HPP

#include "descriptor.hpp"
#include "optical_flow_agent.hpp"

#include <default_params.hpp>
#include <flow_scenes.hpp>
#include <result_values.hpp>
#include <test_frame.hpp>

#include <monocle/sdk/agent_plugin.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace monocle::test {

// Parameter values from the declared defaults, with some overridden.
class FlowParams {
 public:
  explicit FlowParams(const std::map<std::string, double>& numbers = {},
                      const std::map<std::string, std::string>& texts = {})
      : values_(agents::optical_flow::optical_flow_descriptor()) {
    for (const auto& [key, number] : numbers) values_.set(key, number);
    for (const auto& [key, text] : texts) values_.set_text(key, text);
  }
  [[nodiscard]] sdk::Params params() const { return values_.params(); }

 private:
  DefaultParams values_;
};

struct FlowStep {
  std::size_t frame = 0;
  float scene_confidence = 0.0F;  // evaluate_confidence()
  bool processed = false;
  monocle_result result{};
  double true_ttc_s = std::numeric_limits<double>::infinity();

  [[nodiscard]] double value(const char* name) const {
    return find_value(result, name).value_or(std::numeric_limits<double>::quiet_NaN());
  }
};

// What a revision-2 host hands with every frame besides the pixels.
struct FlowContext {
  std::optional<monocle_danger> danger;  // nullopt: as from a revision-1 host
  std::optional<double> speed_mps;       // nullopt: speed unknown
  std::optional<monocle_camera> camera;  // nullopt: no camera section
  std::optional<float> pitch_deg;        // nullopt: orientation unknown
};

inline std::vector<FlowStep> run_flow(const std::vector<SceneFrame>& frames,
                                      const FlowParams& params = FlowParams{},
                                      std::size_t process_every = 1,
                                      const FlowContext& context = FlowContext{}) {
  const sdk::Host host(nullptr);
  agents::optical_flow::OpticalFlowAgent agent(host, params.params());
  std::vector<FlowStep> steps;
  steps.reserve(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const TestFrame test_frame(frames[k].image, k, frames[k].timestamp_s, context.pitch_deg);
    monocle_frame frame = test_frame.frame();
    if (context.camera.has_value()) frame.camera = &*context.camera;
    if (context.danger.has_value()) frame.danger = &*context.danger;
    frame.speed_known = context.speed_mps.has_value() ? 1 : 0;
    frame.speed_mps = context.speed_mps.value_or(0.0);
    FlowStep step;
    step.frame = k;
    step.true_ttc_s = frames[k].true_ttc_s;
    step.scene_confidence = agent.evaluate_confidence(frame);
    if (k % process_every == 0) {
      step.result.struct_size = sizeof(monocle_result);
      sdk::Result writer(step.result);
      agent.process(frame, writer);
      step.processed = true;
    }
    steps.push_back(step);
  }
  return steps;
}

// Processed steps after the first (which only sets up tracking).
inline std::vector<FlowStep> estimates_of(const std::vector<FlowStep>& steps) {
  std::vector<FlowStep> estimates;
  bool first = true;
  for (const FlowStep& step : steps) {
    if (!step.processed) continue;
    if (first) {
      first = false;
      continue;
    }
    estimates.push_back(step);
  }
  return estimates;
}

}  // namespace monocle::test

#endif
