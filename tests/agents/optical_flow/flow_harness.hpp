// Drives an OpticalFlowAgent over a sequence the way the host does:
// evaluate_confidence() on every frame, process() on scheduled frames.
#ifndef MONOCLE_TESTS_AGENTS_OPTICAL_FLOW_FLOW_HARNESS_HPP
#define MONOCLE_TESTS_AGENTS_OPTICAL_FLOW_FLOW_HARNESS_HPP

#include "descriptor.hpp"
#include "optical_flow_agent.hpp"

#include <flow_scenes.hpp>
#include <test_frame.hpp>

#include <monocle/sdk/agent_plugin.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace monocle::test {

// Parameter values from the declared defaults, with some overridden.
class FlowParams {
 public:
  explicit FlowParams(std::map<std::string, double> numbers = {},
                      std::map<std::string, std::string> texts = {})
      : numbers_(std::move(numbers)), texts_(std::move(texts)) {
    const monocle_agent_descriptor& descriptor = optical_flow::optical_flow_descriptor();
    for (uint32_t i = 0; i < descriptor.param_count; ++i) {
      const monocle_param_decl& decl = descriptor.params[i];
      monocle_param_value value{decl.key, decl.type, decl.default_number, decl.default_text};
      if (const auto number = numbers_.find(decl.key); number != numbers_.end()) {
        value.number = number->second;
      }
      if (const auto text = texts_.find(decl.key); text != texts_.end()) {
        value.text = text->second.c_str();
      }
      values_.push_back(value);
    }
  }
  [[nodiscard]] sdk::Params params() const {
    return {values_.data(), static_cast<uint32_t>(values_.size())};
  }

 private:
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> texts_;
  std::vector<monocle_param_value> values_;
};

struct FlowStep {
  std::size_t frame = 0;
  float scene_confidence = 0.0F;  // evaluate_confidence()
  bool processed = false;
  monocle_result result{};
  double true_ttc_s = std::numeric_limits<double>::infinity();

  [[nodiscard]] double value(const char* name) const {
    for (uint32_t i = 0; i < result.value_count; ++i) {
      if (std::string(result.values[i].name) == name) return result.values[i].value;
    }
    return std::numeric_limits<double>::quiet_NaN();
  }
};

inline std::vector<FlowStep> run_flow(const std::vector<SceneFrame>& frames,
                                      const FlowParams& params = FlowParams{},
                                      std::size_t process_every = 1) {
  const sdk::Host host(nullptr);
  optical_flow::OpticalFlowAgent agent(host, params.params());
  std::vector<FlowStep> steps;
  steps.reserve(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const TestFrame frame(frames[k].image, k, frames[k].timestamp_s);
    FlowStep step;
    step.frame = k;
    step.true_ttc_s = frames[k].true_ttc_s;
    step.scene_confidence = agent.evaluate_confidence(frame.frame());
    if (k % process_every == 0) {
      step.result.struct_size = sizeof(monocle_result);
      sdk::Result writer(step.result);
      agent.process(frame.frame(), writer);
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
