// Fitting what agents' confidences mean (docs/calibration.md): per agent, a
// map from stated confidence to the measured probability that its obstacle
// answer is right, and the fused arbiter's weights.
//
// Candidates: isotonic regression (pool adjacent violators, bins merged to a
// least count) and Platt scaling (a logistic curve of the confidence's
// log-odds), each for every answer at once or separately for "obstacle" and
// "clear" answers. The one with the lowest log loss on held-out clips wins:
// folds are whole clips, because neighbouring frames of one clip are nearly
// the same sample and would make any curve look good. The loss is balanced by
// answer (the mean of the obstacle answers' and the clear answers' mean
// losses), so that the rare answer, obstacle, weighs in the choice as much as
// the common one.
#ifndef MONOCLE_EVAL_CONFIDENCE_FIT_HPP
#define MONOCLE_EVAL_CONFIDENCE_FIT_HPP

#include "monocle/ontology/confidence_calibration.hpp"

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace monocle {

// One answer an agent gave afresh, and whether the labels agreed.
struct AnswerSample {
  double confidence = 0.0;
  bool obstacle = false;  // the answer
  bool right = false;
  size_t clip = 0;  // which clip it came from (the folds)
};

struct FitOptions {
  size_t least_bin_count = 30;  // isotonic bins hold at least this many answers
  size_t least_samples = 100;   // an agent (or one of its answers) with fewer is not fitted
  size_t folds = 5;             // held-out folds, by clip
};

// How the winning candidate was chosen, for the command's report.
struct AgentFitReport {
  std::string choice;  // "isotonic, by answer", "platt, any answer", ...
  size_t samples = 0;
  double held_out_log_loss = 0.0;            // the winner's (balanced), on clips not fitted on
  double stated_log_loss = 0.0;              // the stated confidence's (balanced), same answers
  std::map<std::string, double> candidates;  // every candidate's held-out (balanced) log loss
};

ConfidenceMap fit_isotonic(const std::vector<AnswerSample>& samples, size_t least_bin_count);
ConfidenceMap fit_platt(const std::vector<AnswerSample>& samples);

// Mean -log p(outcome) of `map` on `samples`.
double log_loss(const ConfidenceMap& map, const std::vector<AnswerSample>& samples);

// The agent's calibration (agent_id and version left to the caller), or
// empty with fewer than options.least_samples answers.
std::optional<AgentCalibration> fit_agent(const std::vector<AnswerSample>& samples,
                                          const FitOptions& options, AgentFitReport& report);

// One frame for the fused arbiter: each agent's calibrated log-odds of an
// obstacle (0 when it took no part), and the label.
struct FusionSample {
  std::vector<double> log_odds;  // one per agent, in a fixed order
  bool obstacle = false;
};

struct FusionFit {
  std::vector<double> weights;  // >= 0, one per agent
  double bias = 0.0;
};

// Logistic regression of the label on the log-odds, weights pulled towards 1
// (agents taken as independent evidence) by an L2 penalty `pull` and kept
// non-negative: an agent is never trusted upside down.
FusionFit fit_fusion(const std::vector<FusionSample>& samples, size_t agents, double pull = 10.0);

}  // namespace monocle

#endif
