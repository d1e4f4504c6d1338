#include "monocle/eval/confidence_fit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace monocle {
namespace {

double logit(double confidence) {
  const double c = std::clamp(confidence, 1e-4, 1.0 - 1e-4);
  return std::log(c / (1.0 - c));
}

double sigmoid(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

double outcome_loss(double probability, bool right) {
  const double p = std::clamp(probability, 1e-6, 1.0 - 1e-6);
  return -(right ? std::log(p) : std::log(1.0 - p));
}

struct Block {
  double confidence_sum = 0.0;
  double right_sum = 0.0;
  size_t count = 0;
  [[nodiscard]] double mean_right() const { return right_sum / static_cast<double>(count); }
  void add(const Block& other) {
    confidence_sum += other.confidence_sum;
    right_sum += other.right_sum;
    count += other.count;
  }
};

// A candidate: how to fit, on which answers.
enum class Split { any, by_answer };

struct Candidate {
  CalibrationMethod method;
  Split split;
  [[nodiscard]] std::string name() const {
    return fmt::format("{}, {}", method == CalibrationMethod::isotonic ? "isotonic" : "platt",
                       split == Split::any ? "any answer" : "by answer");
  }
};

ConfidenceMap fit_with(CalibrationMethod method, const std::vector<AnswerSample>& samples,
                       const FitOptions& options) {
  return method == CalibrationMethod::isotonic ? fit_isotonic(samples, options.least_bin_count)
                                               : fit_platt(samples);
}

std::vector<AnswerSample> with_answer(const std::vector<AnswerSample>& samples, bool obstacle) {
  std::vector<AnswerSample> kept;
  std::copy_if(samples.begin(), samples.end(), std::back_inserter(kept),
               [&](const AnswerSample& s) { return s.obstacle == obstacle; });
  return kept;
}

// The candidate fitted on `train`, or empty when a split leaves an answer
// with too few samples to fit.
std::optional<AgentCalibration> fit_candidate(const Candidate& candidate,
                                              const std::vector<AnswerSample>& train,
                                              const FitOptions& options) {
  AgentCalibration fitted;
  if (candidate.split == Split::any) {
    fitted.any_answer = fit_with(candidate.method, train, options);
    return fitted;
  }
  const std::vector<AnswerSample> obstacle = with_answer(train, true);
  const std::vector<AnswerSample> clear = with_answer(train, false);
  if (obstacle.size() < options.least_samples || clear.size() < options.least_samples) {
    return std::nullopt;
  }
  fitted.obstacle_answer = fit_with(candidate.method, obstacle, options);
  fitted.clear_answer = fit_with(candidate.method, clear, options);
  return fitted;
}

// Mean log loss of `probability_right` on `samples`, balanced by answer: the
// mean over obstacle answers and the mean over clear answers count alike.
// Obstacle answers are rare (one in ten or fewer for most agents), so over all
// answers at once a map that is poor on them but good on clear ones wins the
// choice, and on unseen clips it turns real obstacles down (docs/calibration.md).
template <typename ProbabilityRight>
double balanced_loss(const std::vector<AnswerSample>& samples,
                     const ProbabilityRight& probability_right) {
  std::array<double, 2> sum{};
  std::array<size_t, 2> count{};
  for (const AnswerSample& s : samples) {
    const size_t kind = s.obstacle ? 1 : 0;
    sum[kind] += outcome_loss(probability_right(s), s.right);
    ++count[kind];
  }
  double total = 0.0;
  size_t kinds = 0;
  for (size_t kind = 0; kind < 2; ++kind) {
    if (count[kind] == 0) continue;
    total += sum[kind] / static_cast<double>(count[kind]);
    ++kinds;
  }
  return kinds == 0 ? 0.0 : total / static_cast<double>(kinds);
}

double loss_of(const AgentCalibration& calibration, const std::vector<AnswerSample>& samples) {
  return balanced_loss(samples, [&](const AnswerSample& s) {
    return calibration.probability_right(s.obstacle, s.confidence);
  });
}

// Fold of each clip: clips dealt round-robin into at most `folds` folds.
std::vector<size_t> fold_of_clips(const std::vector<AnswerSample>& samples, size_t folds,
                                  size_t& fold_count) {
  std::vector<size_t> clips;
  clips.reserve(samples.size());
  for (const AnswerSample& s : samples) clips.push_back(s.clip);
  std::sort(clips.begin(), clips.end());
  clips.erase(std::unique(clips.begin(), clips.end()), clips.end());
  fold_count = std::min(folds, clips.size());
  const size_t largest = clips.empty() ? 0 : clips.back();
  std::vector<size_t> fold(largest + 1, 0);
  for (size_t i = 0; i < clips.size(); ++i) fold[clips[i]] = i % std::max<size_t>(1, fold_count);
  return fold;
}

// Held-out log loss of `candidate` (balanced by answer, as loss_of): fitted
// without each fold, scored on it.
// With one clip only, the frames are split into contiguous halves instead.
std::optional<double> held_out_loss(const Candidate& candidate,
                                    const std::vector<AnswerSample>& samples,
                                    const FitOptions& options) {
  size_t fold_count = 0;
  const std::vector<size_t> fold_of_clip = fold_of_clips(samples, options.folds, fold_count);
  const auto fold_of = [&](size_t index) {
    if (fold_count >= 2) return fold_of_clip[samples[index].clip];
    return index < samples.size() / 2 ? size_t{0} : size_t{1};
  };
  const size_t folds = std::max<size_t>(2, fold_count);
  double sum = 0.0;
  size_t scored = 0;
  for (size_t f = 0; f < folds; ++f) {
    std::vector<AnswerSample> train;
    std::vector<AnswerSample> test;
    for (size_t i = 0; i < samples.size(); ++i)
      (fold_of(i) == f ? test : train).push_back(samples[i]);
    if (test.empty() || train.size() < options.least_samples) continue;
    const std::optional<AgentCalibration> fitted = fit_candidate(candidate, train, options);
    if (!fitted) return std::nullopt;
    sum += loss_of(*fitted, test) * static_cast<double>(test.size());
    scored += test.size();
  }
  if (scored == 0) return std::nullopt;
  return sum / static_cast<double>(scored);
}

}  // namespace

ConfidenceMap fit_isotonic(const std::vector<AnswerSample>& samples, size_t least_bin_count) {
  std::vector<AnswerSample> sorted = samples;
  std::sort(sorted.begin(), sorted.end(), [](const AnswerSample& a, const AnswerSample& b) {
    return a.confidence < b.confidence;
  });
  // Pool adjacent violators: merge neighbours until the share right rises.
  std::vector<Block> blocks;
  for (const AnswerSample& s : sorted) {
    blocks.push_back(Block{s.confidence, s.right ? 1.0 : 0.0, 1});
    while (blocks.size() >= 2 &&
           blocks[blocks.size() - 2].mean_right() >= blocks.back().mean_right()) {
      blocks[blocks.size() - 2].add(blocks.back());
      blocks.pop_back();
    }
  }
  // Too small a bin is noise: merge it into its neighbour (merging two
  // rising blocks keeps the curve rising).
  std::vector<Block> merged;
  for (const Block& block : blocks) {
    if (!merged.empty() && merged.back().count < least_bin_count) {
      merged.back().add(block);
    } else {
      merged.push_back(block);
    }
  }
  if (merged.size() >= 2 && merged.back().count < least_bin_count) {
    merged[merged.size() - 2].add(merged.back());
    merged.pop_back();
  }
  ConfidenceMap map;
  map.method = CalibrationMethod::isotonic;
  map.samples = samples.size();
  double floor = 0.0;
  for (const Block& block : merged) {
    const auto count = static_cast<double>(block.count);
    // Laplace's rule: a bin of 30 right answers is not proof of certainty.
    const double probability = std::max(floor, (block.right_sum + 1.0) / (count + 2.0));
    floor = probability;
    map.knot_confidence.push_back(block.confidence_sum / count);
    map.knot_probability.push_back(probability);
  }
  if (map.knot_confidence.empty()) {
    map.knot_confidence = {0.5};
    map.knot_probability = {0.5};
  }
  return map;
}

ConfidenceMap fit_platt(const std::vector<AnswerSample>& samples) {
  // Newton's method on the logistic log-likelihood of (a, b), with a small
  // ridge so that perfectly separated samples still give finite values.
  double a = 1.0;
  double b = 0.0;
  constexpr double kRidge = 1e-3;
  for (int iteration = 0; iteration < 50; ++iteration) {
    double ga = kRidge * (a - 1.0);
    double gb = kRidge * b;
    double haa = kRidge;
    double hab = 0.0;
    double hbb = kRidge;
    for (const AnswerSample& s : samples) {
      const double x = logit(s.confidence);
      const double p = sigmoid(a * x + b);
      const double y = s.right ? 1.0 : 0.0;
      const double w = p * (1.0 - p);
      ga += (p - y) * x;
      gb += (p - y);
      haa += w * x * x;
      hab += w * x;
      hbb += w;
    }
    const double determinant = haa * hbb - hab * hab;
    if (!(std::fabs(determinant) > 1e-12)) break;
    const double da = (hbb * ga - hab * gb) / determinant;
    const double db = (haa * gb - hab * ga) / determinant;
    a = std::clamp(a - da, -50.0, 50.0);
    b = std::clamp(b - db, -50.0, 50.0);
    if (std::fabs(da) + std::fabs(db) < 1e-9) break;
  }
  ConfidenceMap map;
  map.method = CalibrationMethod::platt;
  map.a = a;
  map.b = b;
  map.samples = samples.size();
  return map;
}

double log_loss(const ConfidenceMap& map, const std::vector<AnswerSample>& samples) {
  double sum = 0.0;
  for (const AnswerSample& s : samples) sum += outcome_loss(map.probability(s.confidence), s.right);
  return samples.empty() ? 0.0 : sum / static_cast<double>(samples.size());
}

std::optional<AgentCalibration> fit_agent(const std::vector<AnswerSample>& samples,
                                          const FitOptions& options, AgentFitReport& report) {
  report = AgentFitReport{};
  report.samples = samples.size();
  if (samples.size() < options.least_samples) return std::nullopt;
  report.stated_log_loss =
      balanced_loss(samples, [](const AnswerSample& s) { return s.confidence; });

  const std::array<Candidate, 4> candidates{
      Candidate{CalibrationMethod::isotonic, Split::any},
      Candidate{CalibrationMethod::platt, Split::any},
      Candidate{CalibrationMethod::isotonic, Split::by_answer},
      Candidate{CalibrationMethod::platt, Split::by_answer}};
  std::optional<Candidate> best;
  double best_loss = std::numeric_limits<double>::infinity();
  for (const Candidate& candidate : candidates) {
    const std::optional<double> loss = held_out_loss(candidate, samples, options);
    if (!loss) continue;
    report.candidates[candidate.name()] = *loss;
    if (*loss < best_loss) {
      best_loss = *loss;
      best = candidate;
    }
  }
  if (!best) return std::nullopt;
  report.choice = best->name();
  report.held_out_log_loss = best_loss;
  return fit_candidate(*best, samples, options);
}

FusionFit fit_fusion(const std::vector<FusionSample>& samples, size_t agents, double pull) {
  // Newton's method on the penalised log-likelihood; parameters are the
  // weights then the bias. The bias is not pulled.
  const size_t n = agents + 1;
  std::vector<double> theta(n, 1.0);
  theta[agents] = 0.0;
  for (int iteration = 0; iteration < 50; ++iteration) {
    std::vector<double> gradient(n, 0.0);
    std::vector<double> hessian(n * n, 0.0);
    for (size_t k = 0; k < agents; ++k) {
      gradient[k] = pull * (theta[k] - 1.0);
      hessian[k * n + k] = pull;
    }
    hessian[agents * n + agents] = 1e-6;
    for (const FusionSample& s : samples) {
      double z = theta[agents];
      for (size_t k = 0; k < agents; ++k) z += theta[k] * s.log_odds[k];
      const double p = sigmoid(z);
      const double residual = p - (s.obstacle ? 1.0 : 0.0);
      const double w = p * (1.0 - p);
      for (size_t i = 0; i < n; ++i) {
        const double xi = i < agents ? s.log_odds[i] : 1.0;
        gradient[i] += residual * xi;
        for (size_t j = 0; j < n; ++j) {
          const double xj = j < agents ? s.log_odds[j] : 1.0;
          hessian[i * n + j] += w * xi * xj;
        }
      }
    }
    // Solve hessian * step = gradient (Gaussian elimination, n is tiny).
    std::vector<double> a = hessian;
    std::vector<double> step = gradient;
    bool singular = false;
    for (size_t c = 0; c < n && !singular; ++c) {
      size_t pivot = c;
      for (size_t r = c + 1; r < n; ++r) {
        if (std::fabs(a[r * n + c]) > std::fabs(a[pivot * n + c])) pivot = r;
      }
      if (std::fabs(a[pivot * n + c]) < 1e-12) {
        singular = true;
        break;
      }
      for (size_t k = 0; k < n; ++k) std::swap(a[c * n + k], a[pivot * n + k]);
      std::swap(step[c], step[pivot]);
      for (size_t r = 0; r < n; ++r) {
        if (r == c) continue;
        const double factor = a[r * n + c] / a[c * n + c];
        for (size_t k = 0; k < n; ++k) a[r * n + k] -= factor * a[c * n + k];
        step[r] -= factor * step[c];
      }
    }
    if (singular) break;
    double moved = 0.0;
    for (size_t i = 0; i < n; ++i) {
      const double delta = step[i] / a[i * n + i];
      theta[i] -= delta;
      if (i < agents) theta[i] = std::clamp(theta[i], 0.0, 20.0);
      moved += std::fabs(delta);
    }
    if (moved < 1e-9) break;
  }
  FusionFit fit;
  fit.weights.assign(theta.begin(), theta.begin() + static_cast<std::ptrdiff_t>(agents));
  fit.bias = std::clamp(theta[agents], -20.0, 20.0);
  return fit;
}

}  // namespace monocle
