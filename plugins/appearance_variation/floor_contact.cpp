#include "floor_contact.hpp"

#include <monocle/plugins/common/median.hpp>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

namespace monocle::agents::appearance_variation {

namespace {

// A row has left the surface when its mean gray or its texture (mean
// |horizontal difference|) is this many spreads away from the surface's
// own rows, plus a floor in gray levels for a spread of nearly zero.
constexpr double kSpreads = 4.0;
constexpr double kMeanFloorGray = 2.0;
constexpr double kTextureFloorGray = 1.5;

// Median and median absolute deviation of the first `count` of `from`,
// worked out in `values` (reused).
std::pair<double, double> median_and_spread(const std::vector<double>& from, size_t count,
                                            std::vector<double>& values) {
  values.assign(from.begin(), from.begin() + static_cast<std::ptrdiff_t>(count));
  const double median = plugins::common::median_of(values);
  for (double& value : values) value = std::fabs(value - median);
  return {median, plugins::common::median_of(values)};
}

// Rows either side of the first differing row searched for the gray step.
constexpr size_t kStepReach = 3;
// Below this step of the row means (across 2 rows) there is no step to
// place the foot on, and the first differing row stands.
constexpr double kFaintStepGray = 2.0;

// Where near row `first` the row means step most (the rendered or optical
// blur makes the first differing row a little early), to a fraction of a
// row by a parabola through the step and its neighbours; `first` when the
// surface and what is below differ in texture only. In continuous
// coordinates relative to the first row of `means`.
double refine_at_step(const std::vector<double>& means, size_t first) {
  const auto step_at = [&](size_t i) {
    return (i == 0 || i + 1 >= means.size()) ? 0.0 : std::fabs(means[i + 1] - means[i - 1]);
  };
  size_t best = first;
  const size_t from = first > kStepReach ? first - kStepReach : 1;
  for (size_t i = from; i <= first + kStepReach && i + 1 < means.size(); ++i) {
    if (step_at(i) > step_at(best)) best = i;
  }
  if (step_at(best) < kFaintStepGray) return static_cast<double>(first);
  const double left = step_at(best - 1);
  const double middle = step_at(best);
  const double right = step_at(best + 1);
  const double curvature = left - 2.0 * middle + right;
  const double offset =
      curvature < 0.0 ? std::clamp(0.5 * (left - right) / curvature, -0.5, 0.5) : 0.0;
  // The step centred on row i lies between rows i - 1 and i + 1: on the
  // boundary i + 0.5 in continuous coordinates.
  return static_cast<double>(best) + offset + 0.5;
}

// Source row (continuous coordinates) where the surface ends below its
// lowest plain cell `row`, in the pixel columns of `column`: the first of
// two consecutive rows that no longer look like the surface's own rows, in
// mean gray or in texture. Both matter: a floor may be as bright as the
// wall and differ only in its grain, or be as smooth and differ in tone.
// Full resolution, since at 5 m one working pixel is several centimetres.
double find_foot_row(const LowVariationRegionFinder& finder, const cv::Mat& source, int column,
                     int row, FloorContactScratch& scratch) {
  const cv::Rect lower = finder.cell_rect(source.size(), column, row);
  // Down to the end of the second cell below: a foot lying on the boundary
  // of a cell spoils that cell (it is no longer plain) although the step
  // itself is in the next one.
  const cv::Rect last =
      finder.cell_rect(source.size(), column, std::min(row + 2, finder.rows() - 1));
  const int top = lower.y;
  const int bottom = last.y + last.height;  // exclusive
  const int reference_rows = std::max(2, lower.height / 2);
  std::vector<double>& means = scratch.means;
  std::vector<double>& textures = scratch.textures;
  means.clear();
  textures.clear();
  const int width = lower.width;
  for (int y = top; y < bottom; ++y) {
    // Integer sums, scaled as cv::mean scales them (by the reciprocal).
    const uint8_t* const line = source.ptr<uint8_t>(y) + lower.x;
    int64_t sum = line[0];
    int64_t steps = 0;
    for (int x = 1; x < width; ++x) {
      sum += line[x];
      steps += std::abs(line[x] - line[x - 1]);
    }
    means.push_back(static_cast<double>(sum) * (1.0 / width));
    textures.push_back(width > 1 ? static_cast<double>(steps) * (1.0 / (width - 1)) : 0.0);
  }
  // The surface's own rows: the upper half of its lowest cell.
  const auto count = static_cast<size_t>(reference_rows);
  const auto [mean_ref, mean_spread] = median_and_spread(means, count, scratch.work);
  const auto [texture_ref, texture_spread] = median_and_spread(textures, count, scratch.work);
  const double mean_limit = kSpreads * mean_spread + kMeanFloorGray;
  const double texture_limit = kSpreads * texture_spread + kTextureFloorGray;
  // Plain copies: a lambda capturing structured bindings is C++20 that
  // clang-tidy's clang does not parse yet.
  const double surface_mean = mean_ref;
  const double surface_texture = texture_ref;
  const auto differs = [&](size_t i) {
    return std::fabs(means[i] - surface_mean) > mean_limit ||
           textures[i] - surface_texture > texture_limit;
  };
  for (auto i = static_cast<size_t>(reference_rows); i + 1 < means.size(); ++i) {
    if (differs(i) && differs(i + 1)) {
      return static_cast<double>(top) + refine_at_step(means, i);
    }
  }
  // Nothing differs in the window: the surface goes on at least to its end
  // (to the image bottom, when the foot is just below the view).
  return static_cast<double>(bottom);
}

}  // namespace

FloorContact find_floor_contact(const LowVariationRegionFinder& finder, const cv::Mat& source,
                                const plugins::common::FloorCamera& camera,
                                FloorContactScratch& scratch) {
  FloorContact contact;
  const cv::Size source_size = source.size();
  contact.bottom_bound_m = plugins::common::floor_distance_m(
      camera, {source_size.width / 2.0, static_cast<double>(source_size.height)});
  const cv::Mat& mask = finder.surface_mask();
  std::vector<std::pair<double, double>>& distances = scratch.distances;
  std::vector<double>& seen = scratch.seen;
  distances.clear();
  seen.clear();
  // Room for the most any frame can need, so the buffers never grow again.
  const auto columns = static_cast<size_t>(finder.columns());
  const auto rows = static_cast<size_t>(source_size.height);
  distances.reserve(columns);
  seen.reserve(columns);
  scratch.means.reserve(rows);
  scratch.textures.reserve(rows);
  scratch.work.reserve(rows);
  for (int column = 0; column < finder.columns(); ++column) {
    if (!finder.is_central_column(column)) continue;
    int lowest = -1;
    for (int row = finder.rows() - 1; row >= 0 && lowest < 0; --row) {
      if (mask.at<uint8_t>(row, column) != 0) lowest = row;
    }
    if (lowest < 0) continue;
    ++contact.central_columns;
    if (lowest == finder.rows() - 1) {
      // Reaches the image bottom: the contact is out of view, nearer than
      // the bottom row. Counted as that bound, so that a surface met at a
      // slant (its contact a diagonal) is as near as its nearer part.
      distances.emplace_back(contact.bottom_bound_m, static_cast<double>(source_size.height));
      continue;
    }
    ++contact.visible_columns;
    const cv::Rect cell = finder.cell_rect(source_size, column, lowest);
    const double u = cell.x + cell.width / 2.0;
    const double v = find_foot_row(finder, source, column, lowest, scratch);
    distances.emplace_back(plugins::common::floor_distance_m(camera, {u, v}), v);
    seen.push_back(distances.back().first);
  }
  // Seen in at least half the columns: a surface standing on the floor, not
  // one hanging into the bottom of the view.
  if (contact.central_columns == 0 || 2 * contact.visible_columns < contact.central_columns) {
    return contact;
  }
  std::sort(distances.begin(), distances.end());
  const auto& quartile = distances[distances.size() / 4];
  contact.distance_m = quartile.first;
  contact.contact_row_px = quartile.second;
  contact.bounded = quartile.second >= static_cast<double>(source_size.height);
  std::sort(seen.begin(), seen.end());
  contact.seen_distance_m = seen[seen.size() / 4];
  return contact;
}

}  // namespace monocle::agents::appearance_variation
