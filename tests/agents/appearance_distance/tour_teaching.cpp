#include "tour_teaching.hpp"

#include "test_frame.hpp"

#include <monocle/sdk/agent_plugin.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace monocle::test {

scene::Scenario scenario_named(const std::string& name, uint32_t seed) {
  for (const scene::Scenario& s : scene::standard_scenarios(seed)) {
    if (s.name == name) return s;
  }
  throw std::invalid_argument("no scenario " + name);
}

void teach(agents::appearance_distance::AppearanceDistanceAgent& agent, const char* teacher,
           uint64_t frame, double confidence, std::optional<double> distance_m) {
  monocle_message message{};
  message.struct_size = sizeof(message);
  message.sender = teacher;
  message.performative = MONOCLE_INFORM;
  message.frame = frame;
  message.concept_name = "obstacle";
  message.value = confidence;
  agent.on_message(message);
  if (distance_m.has_value()) {
    message.concept_name = "distance";
    message.value = *distance_m;
    agent.on_message(message);
  }
}

std::vector<TourFrame> drive_tour(agents::appearance_distance::AppearanceDistanceAgent& agent,
                                  const scene::Scenario& scenario, bool teach_truth,
                                  uint64_t first_sequence) {
  std::vector<TourFrame> frames;
  monocle_danger danger{};
  danger.struct_size = sizeof(danger);
  danger.distance_m = scenario.rule.danger_distance_m;
  danger.ttc_s = scenario.rule.danger_ttc_s.value_or(0.0);
  for (int i = 0; i < scenario.frames; ++i) {
    const scene::RenderedFrame rendered = scene::render_frame(scenario, i);
    const uint64_t sequence = first_sequence + static_cast<uint64_t>(i);
    const TestFrame test_frame(rendered.image, sequence, i / scenario.fps,
                               static_cast<float>(rendered.truth.pitch_deg));
    monocle_frame frame = test_frame.frame();
    frame.danger = &danger;
    TourFrame answer;
    answer.frame = i;
    answer.truth_m = rendered.truth.distance_m;
    (void)agent.evaluate_confidence(frame);
    monocle_result result{};
    result.struct_size = sizeof(result);
    sdk::Result writer(result);
    agent.process(frame, writer);
    answer.confidence = result.confidence;
    if (result.has_distance != 0) answer.predicted_m = result.distance_m;
    frames.push_back(answer);
    if (teach_truth) teach(agent, "optical_flow", sequence, 0.9, rendered.truth.distance_m);
  }
  return frames;
}

double median_error_m(const std::vector<TourFrame>& frames, std::optional<double> constant) {
  std::vector<double> errors;
  for (const TourFrame& frame : frames) {
    if (!frame.truth_m.has_value()) continue;
    const std::optional<double> predicted = constant.has_value() ? constant : frame.predicted_m;
    if (!predicted.has_value()) continue;
    errors.push_back(std::fabs(*predicted - *frame.truth_m));
  }
  if (errors.empty()) return NAN;
  std::nth_element(errors.begin(), errors.begin() + static_cast<std::ptrdiff_t>(errors.size() / 2),
                   errors.end());
  return errors[errors.size() / 2];
}

double median_truth_m(const std::vector<TourFrame>& frames) {
  std::vector<double> truths;
  for (const TourFrame& frame : frames) {
    if (frame.truth_m.has_value()) truths.push_back(*frame.truth_m);
  }
  if (truths.empty()) return NAN;
  std::nth_element(truths.begin(), truths.begin() + static_cast<std::ptrdiff_t>(truths.size() / 2),
                   truths.end());
  return truths[truths.size() / 2];
}

}  // namespace monocle::test
