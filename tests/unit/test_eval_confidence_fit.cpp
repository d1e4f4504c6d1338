// Choosing an agent's confidence map (tools/eval/confidence_fit): the held-out
// log loss that picks the map weighs obstacle and clear answers alike, so a
// map that is poor on the rare obstacle answers cannot win on the common clear
// ones.
#include <monocle/eval/confidence_fit.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

namespace {

using monocle::AgentFitReport;
using monocle::AnswerSample;
using monocle::FitOptions;

// Ten clips alike: each has 180 clear answers, all right, and 20 obstacle
// answers, every other one right; the stated confidences rise from 0.6 to 0.9
// without meaning anything.
std::vector<AnswerSample> rare_obstacles_half_right() {
  std::vector<AnswerSample> samples;
  double confidence = 0.6;
  for (size_t clip = 0; clip < 10; ++clip) {
    for (int i = 0; i < 180; ++i)
      samples.push_back(AnswerSample{confidence += 1.5e-4, false, true, clip});
    for (int i = 0; i < 20; ++i)
      samples.push_back(AnswerSample{confidence += 1.5e-4, true, i % 2 == 1, clip});
  }
  return samples;
}

double loss(double probability, bool right) {
  return -std::log(right ? probability : 1.0 - probability);
}

// The mean loss of `map` on the test answers of one kind.
double mean_loss(const monocle::ConfidenceMap& map, const std::vector<AnswerSample>& test,
                 bool obstacle) {
  double sum = 0.0;
  size_t count = 0;
  for (const AnswerSample& s : test) {
    if (s.obstacle != obstacle) continue;
    sum += loss(map.probability(s.confidence), s.right);
    ++count;
  }
  return sum / static_cast<double>(count);
}

TEST(EvalConfidenceFit, HeldOutLossWeighsObstacleAndClearAnswersAlike) {
  const std::vector<AnswerSample> samples = rare_obstacles_half_right();
  AgentFitReport report;
  ASSERT_TRUE(monocle::fit_agent(samples, FitOptions{}, report).has_value());
  // The folds: clip c is held out in fold c % 5. Each fold's map is fitted on
  // the other eight clips and scored on its two, per answer kind.
  double balanced = 0.0;
  double over_all_answers = 0.0;
  for (size_t fold = 0; fold < 5; ++fold) {
    std::vector<AnswerSample> train;
    std::vector<AnswerSample> test;
    for (const AnswerSample& s : samples) (s.clip % 5 == fold ? test : train).push_back(s);
    const monocle::ConfidenceMap map = monocle::fit_isotonic(train, FitOptions{}.least_bin_count);
    const double clear = mean_loss(map, test, false);
    const double obstacle = mean_loss(map, test, true);
    balanced += (clear + obstacle) / 2.0 / 5.0;
    over_all_answers += (0.9 * clear + 0.1 * obstacle) / 5.0;
  }
  ASSERT_EQ(report.candidates.count("isotonic, any answer"), 1U);
  EXPECT_NEAR(report.candidates.at("isotonic, any answer"), balanced, 1e-9);
  // The obstacle answers, a tenth of them, count half: far from the loss over
  // all answers at once.
  EXPECT_GT(balanced, over_all_answers + 0.3);
  // The stated confidence's loss is balanced the same way.
  double stated_clear = 0.0;
  double stated_obstacle = 0.0;
  for (const AnswerSample& s : samples)
    (s.obstacle ? stated_obstacle : stated_clear) += loss(s.confidence, s.right);
  EXPECT_NEAR(report.stated_log_loss, (stated_clear / 1800.0 + stated_obstacle / 200.0) / 2.0,
              1e-9);
}

TEST(EvalConfidenceFit, SeparateMapsWinWhenTheAnswersMeanDifferentThings) {
  // Clear answers are always right, obstacle answers right half the time: one
  // map per answer is what the data say, and the held-out loss picks it.
  AgentFitReport report;
  const auto fitted = monocle::fit_agent(rare_obstacles_half_right(), FitOptions{}, report);
  ASSERT_TRUE(fitted.has_value());
  EXPECT_NE(report.choice.find("by answer"), std::string::npos) << report.choice;
  EXPECT_LT(report.held_out_log_loss, report.candidates.at("isotonic, any answer"));
  EXPECT_NEAR(fitted->probability_right(true, 0.8), 0.5, 0.1);
  EXPECT_GT(fitted->probability_right(false, 0.8), 0.98);
}

TEST(EvalConfidenceFit, AnAgentWithOnlyOneAnswerKindIsScoredOnThatKind) {
  // Only clear answers, 80 % right: the balanced loss is that kind's mean.
  std::vector<AnswerSample> samples;
  for (size_t clip = 0; clip < 5; ++clip)
    for (int i = 0; i < 50; ++i) samples.push_back(AnswerSample{0.8, false, i % 5 != 0, clip});
  // (every confidence alike: only the stated loss is checked exactly)
  AgentFitReport report;
  ASSERT_TRUE(monocle::fit_agent(samples, FitOptions{}, report).has_value());
  EXPECT_NEAR(report.stated_log_loss, 0.8 * loss(0.8, true) + 0.2 * loss(0.8, false), 1e-9);
  // Splitting by answer leaves no obstacle answers to fit: not a candidate.
  EXPECT_EQ(report.candidates.count("isotonic, by answer"), 0U);
}

}  // namespace
