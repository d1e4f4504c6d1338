// The learner learns: taught the ground-truth distances of one generated
// tour, it tells the distances of another tour (another seed: other camera
// height, speed, distances, lighting and textures) it was never taught.
//
// "Before learning" is defined as the error of the best answer an agent
// can give that has learnt the teacher's distances but nothing of their
// appearance: the median of the taught distances, said on every frame (the
// untrained agent itself says nothing at all, which has no error to
// compare). "After learning" is the agent's own answer on the untaught
// tour. Both are medians of |answer - truth| over the frames the labels
// give a distance. The agent must at least halve the error, on each of
// four pairs of tours (each seed of the default suite taught once).
//
// Prints the figures quoted in docs/results.md ("Agents that teach each
// other"); with MONOCLE_LEARNING_CSV=FILE also writes every frame of the
// untaught tour (frame, truth, prediction, confidence) for tools/plot_learning.py.
#include "descriptor.hpp"
#include "tour_teaching.hpp"

#include "default_params.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace {

using monocle::agents::appearance_distance::appearance_distance_descriptor;
using monocle::agents::appearance_distance::AppearanceDistanceAgent;

void write_csv(const char* file, const std::vector<monocle::test::TourFrame>& frames,
               double constant_m) {
  std::ofstream out(file);
  out << "frame,truth_m,predicted_m,confidence,constant_m\n";
  for (const auto& frame : frames) {
    out << frame.frame << ',';
    if (frame.truth_m) out << *frame.truth_m;
    out << ',';
    if (frame.predicted_m) out << *frame.predicted_m;
    out << ',' << frame.confidence << ',' << constant_m << '\n';
  }
}

struct PairFigures {
  double before_m = 0.0;
  double after_m = 0.0;
  int answered = 0;
  int labelled = 0;
};

// Taught the truth of mixed_tour-s<taught_seed>, then told mixed_tour-s<told_seed>.
PairFigures teach_then_tell(uint32_t taught_seed, uint32_t told_seed) {
  const monocle::test::DefaultParams params(appearance_distance_descriptor());
  AppearanceDistanceAgent agent(monocle::sdk::Host(nullptr), params.params());
  const auto taught = monocle::test::drive_tour(
      agent, monocle::test::scenario_named("mixed_tour", taught_seed), /*teach_truth=*/true);
  const double constant_m = monocle::test::median_truth_m(taught);
  EXPECT_GE(agent.model().size(), 30U);
  // Frame numbers go on, as in one long run of the host; nothing is taught.
  const auto told = monocle::test::drive_tour(
      agent, monocle::test::scenario_named("mixed_tour", told_seed), /*teach_truth=*/false, 1000);
  PairFigures figures;
  figures.before_m = monocle::test::median_error_m(told, constant_m);
  figures.after_m = monocle::test::median_error_m(told, std::nullopt);
  for (const auto& frame : told) {
    if (!frame.truth_m) continue;
    ++figures.labelled;
    if (frame.predicted_m) ++figures.answered;
  }
  std::printf(
      "taught mixed_tour-s%u (%zu frames, %llu samples), told mixed_tour-s%u: median error "
      "before learning (constant %.2f m) %.3f m, after %.3f m (%.2f of before), answered %d of "
      "%d labelled frames, held-out median relative error on the taught tour %.3f\n",
      taught_seed, taught.size(), static_cast<unsigned long long>(agent.model().samples()),
      told_seed, constant_m, figures.before_m, figures.after_m, figures.after_m / figures.before_m,
      figures.answered, figures.labelled, agent.held_out().median().value_or(-1.0));
  if (const char* csv = std::getenv("MONOCLE_LEARNING_CSV"); csv != nullptr && taught_seed == 1) {
    write_csv(csv, told, constant_m);
  }
  return figures;
}

// Every seed of the default suite taught once, told the next one's tour.
TEST(AppearanceDistanceTours, TaughtOnOneTourItHalvesTheErrorOnAnother) {
  for (const auto& [taught, told] :
       std::vector<std::pair<uint32_t, uint32_t>>{{1, 2}, {2, 3}, {3, 4}, {4, 1}}) {
    SCOPED_TRACE("taught s" + std::to_string(taught) + ", told s" + std::to_string(told));
    const PairFigures figures = teach_then_tell(taught, told);
    EXPECT_GT(figures.answered, figures.labelled / 2) << "a taught agent answers most frames";
    EXPECT_LE(figures.after_m, 0.5 * figures.before_m);
  }
}

}  // namespace
