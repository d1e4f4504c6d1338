#include "exemplar_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace monocle::agents::appearance_distance {
namespace {

// Keeps a dimension that barely varies (a constant saturation on a gray
// source) from being blown up into noise by its tiny spread.
constexpr double kLeastVariance = 1e-6;
// Inverse-distance weights: keeps an exact match finite.
constexpr double kWeightFloor = 1e-3;

}  // namespace

ExemplarModel::ExemplarModel(int dimension, int neighbours, int capacity)
    : dimension_(dimension), neighbours_(neighbours), capacity_(capacity) {
  if (dimension < 1 || neighbours < 1 || capacity < 1) {
    throw std::invalid_argument("exemplar model: dimension, neighbours and capacity must be >= 1");
  }
  snapshot_.mean.assign(static_cast<size_t>(dimension), 0.0);
  snapshot_.m2.assign(static_cast<size_t>(dimension), 0.0);
}

std::vector<double> ExemplarModel::inverse_scales() const {
  std::vector<double> scale(static_cast<size_t>(dimension_), 1.0);
  if (snapshot_.samples < 2) return scale;
  const auto count = static_cast<double>(snapshot_.samples - 1);
  for (size_t i = 0; i < scale.size(); ++i) {
    scale[i] = 1.0 / std::sqrt(std::max(snapshot_.m2[i] / count, kLeastVariance));
  }
  return scale;
}

double ExemplarModel::squared_distance(const Features& a, const Features& b,
                                       const std::vector<double>& inverse_scale) {
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double d = (static_cast<double>(a[i]) - b[i]) * inverse_scale[i];
    sum += d * d;
  }
  return sum;
}

void ExemplarModel::learn(const Features& features, double distance_m) {
  if (features.size() != static_cast<size_t>(dimension_)) {
    throw std::invalid_argument("exemplar model: features of the wrong dimension");
  }
  if (!(distance_m > 0.0) || !std::isfinite(distance_m)) return;
  // Welford's running mean and variance, per dimension.
  ++snapshot_.samples;
  const auto count = static_cast<double>(snapshot_.samples);
  for (size_t i = 0; i < features.size(); ++i) {
    const double delta = features[i] - snapshot_.mean[i];
    snapshot_.mean[i] += delta / count;
    snapshot_.m2[i] += delta * (features[i] - snapshot_.mean[i]);
  }
  Exemplar exemplar{features, static_cast<float>(std::log(distance_m))};
  auto& exemplars = snapshot_.exemplars;
  if (exemplars.size() < static_cast<size_t>(capacity_)) {
    exemplars.push_back(std::move(exemplar));
    return;
  }
  const std::vector<double> scale = inverse_scales();
  size_t nearest = 0;
  double best = squared_distance(exemplars[0].features, features, scale);
  for (size_t i = 1; i < exemplars.size(); ++i) {
    const double d = squared_distance(exemplars[i].features, features, scale);
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  exemplars[nearest] = std::move(exemplar);
}

std::optional<Prediction> ExemplarModel::predict(const Features& features) const {
  const auto& exemplars = snapshot_.exemplars;
  if (exemplars.empty() || features.size() != static_cast<size_t>(dimension_)) return std::nullopt;
  const std::vector<double> scale = inverse_scales();
  std::vector<std::pair<double, float>> ranked;  // (squared distance, log distance)
  ranked.reserve(exemplars.size());
  for (const Exemplar& exemplar : exemplars) {
    ranked.emplace_back(squared_distance(exemplar.features, features, scale),
                        exemplar.log_distance);
  }
  const size_t k = std::min(ranked.size(), static_cast<size_t>(neighbours_));
  std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(k), ranked.end(),
                    [](const auto& a, const auto& b) { return a.first < b.first; });
  double weight_sum = 0.0;
  double log_sum = 0.0;
  for (size_t i = 0; i < k; ++i) {
    const double weight = 1.0 / std::max(std::sqrt(ranked[i].first), kWeightFloor);
    weight_sum += weight;
    log_sum += weight * ranked[i].second;
  }
  return Prediction{std::exp(log_sum / weight_sum), std::sqrt(ranked[0].first)};
}

void ExemplarModel::restore(ModelSnapshot snapshot) {
  if (snapshot.mean.size() != static_cast<size_t>(dimension_) ||
      snapshot.m2.size() != static_cast<size_t>(dimension_)) {
    throw std::invalid_argument("exemplar model: restored statistics of the wrong dimension");
  }
  if (snapshot.exemplars.size() > static_cast<size_t>(capacity_)) {
    snapshot.exemplars.resize(static_cast<size_t>(capacity_));
  }
  snapshot_ = std::move(snapshot);
}

}  // namespace monocle::agents::appearance_distance
