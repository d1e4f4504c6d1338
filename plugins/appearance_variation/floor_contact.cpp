#include "floor_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace monocle::agents::appearance_variation {

namespace {

// Below this gray step (per 2 working px) the edge is too faint to place
// within the cell, and the cell boundary is taken instead.
constexpr double kFaintEdgeGray = 1.5;

// Working-image row (continuous coordinates) of the bottom edge between the
// region's cell `row` and the cell below, in the pixel columns `columns`.
double refine_edge_row(const LowVariationRegionFinder& finder, const cv::Mat& working, int column,
                       int row) {
  const cv::Rect lower = finder.cell_rect(working.size(), column, row);
  const cv::Rect below = finder.cell_rect(working.size(), column, row + 1);
  const int top = lower.y;
  const int bottom = below.y + below.height;  // exclusive
  std::vector<double> profile(static_cast<size_t>(bottom - top));
  for (int y = top; y < bottom; ++y) {
    profile[static_cast<size_t>(y - top)] =
        cv::mean(working(cv::Rect(lower.x, y, lower.width, 1)))[0];
  }
  double best_step = 0.0;
  double best_row = static_cast<double>(below.y);
  for (size_t i = 1; i + 1 < profile.size(); ++i) {
    const double step = std::fabs(profile[i + 1] - profile[i - 1]);
    if (step > best_step) {
      best_step = step;
      best_row = static_cast<double>(top) + static_cast<double>(i) + 0.5;
    }
  }
  return best_step >= kFaintEdgeGray ? best_row : static_cast<double>(below.y);
}

}  // namespace

FloorContact find_floor_contact(const LowVariationRegionFinder& finder, const cv::Mat& working,
                                const cv::Size& source_size,
                                const plugins::common::FloorCamera& camera) {
  FloorContact contact;
  const double scale_x = static_cast<double>(source_size.width) / working.cols;
  const double scale_y = static_cast<double>(source_size.height) / working.rows;
  contact.bottom_bound_m = plugins::common::floor_distance_m(
      camera, {source_size.width / 2.0, static_cast<double>(source_size.height)});
  const cv::Mat& mask = finder.surface_mask();
  std::vector<std::pair<double, double>> distances;  // (metres, source row)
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
    const cv::Rect cell = finder.cell_rect(working.size(), column, lowest);
    const double u = (cell.x + cell.width / 2.0) * scale_x;
    const double v = refine_edge_row(finder, working, column, lowest) * scale_y;
    distances.emplace_back(plugins::common::floor_distance_m(camera, {u, v}), v);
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
  return contact;
}

}  // namespace monocle::agents::appearance_variation
