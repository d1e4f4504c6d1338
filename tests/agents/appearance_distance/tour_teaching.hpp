// Drives an appearance_distance agent over a generated tour (rendered here,
// in memory, by the scene generator's library: nothing depends on a
// pre-rendered build/scenarios), optionally teaching it the tour's ground
// truth distances the way the host's message space would: after frame N,
// an "obstacle" (confidence) and a "distance" broadcast about frame N from
// a teacher, delivered before frame N+1's calls.
#ifndef MONOCLE_TESTS_APPEARANCE_DISTANCE_TOUR_TEACHING_HPP
#define MONOCLE_TESTS_APPEARANCE_DISTANCE_TOUR_TEACHING_HPP

#include "appearance_distance_agent.hpp"

#include <monocle/scenegen/scenarios.hpp>
#include <monocle/scenegen/sequence.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace monocle::test {

// One frame of a tour as the agent answered it.
struct TourFrame {
  int frame = 0;
  std::optional<double> truth_m;      // the label's distance (empty: nothing near the path)
  std::optional<double> predicted_m;  // the agent's distance (empty: it said nothing)
  float confidence = 0.0F;
};

[[nodiscard]] scene::Scenario scenario_named(const std::string& name, uint32_t seed);

// Sends `agent` one teacher's label about `frame`, as the host would.
void teach(agents::appearance_distance::AppearanceDistanceAgent& agent, const char* teacher,
           uint64_t frame, double confidence, std::optional<double> distance_m);

// Every frame of `scenario` through the agent (evaluate_confidence, then
// process), numbered from `first_sequence`. With `teach_truth`, each
// frame's ground-truth distance is taught after the frame.
std::vector<TourFrame> drive_tour(agents::appearance_distance::AppearanceDistanceAgent& agent,
                                  const scene::Scenario& scenario, bool teach_truth,
                                  uint64_t first_sequence = 0);

// Median of |predicted - truth| over the frames with both, in metres;
// `constant` replaces the agent's prediction on every frame with a truth.
[[nodiscard]] double median_error_m(const std::vector<TourFrame>& frames,
                                    std::optional<double> constant = std::nullopt);
[[nodiscard]] double median_truth_m(const std::vector<TourFrame>& frames);

}  // namespace monocle::test

#endif
