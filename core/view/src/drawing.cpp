#include "monocle/view/drawing.hpp"

#include "monocle/view/palette.hpp"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace monocle {
namespace {

int scaled(double value, double scale) {
  return std::max(1, static_cast<int>(std::lround(value * scale)));
}

cv::Point scaled_point(const cv::Point2d& point, double pixel_scale) {
  return {static_cast<int>(std::lround(point.x * pixel_scale)),
          static_cast<int>(std::lround(point.y * pixel_scale))};
}

}  // namespace

int SlotAxis::x(double slot) const {
  return area.x +
         static_cast<int>(slot * area.width / static_cast<double>(std::max<size_t>(slots, 1)));
}

int SlotAxis::y(double confidence) const {
  return area.y + area.height - static_cast<int>(std::clamp(confidence, 0.0, 1.0) * area.height);
}

void draw_confidence_lines(cv::Mat& canvas, const SlotAxis& axis,
                           const std::vector<ConfidenceSeries>& series, int thickness) {
  std::vector<cv::Point> points;
  for (const ConfidenceSeries& line : series) {
    points.clear();
    for (const auto& [slot, confidence] : line.points) {
      points.emplace_back(axis.x(static_cast<double>(slot) + 0.5), axis.y(confidence));
    }
    if (points.size() > 1)
      cv::polylines(canvas, points, false, line.colour, thickness, cv::LINE_AA);
  }
}

void draw_slot_cells(cv::Mat& canvas, const SlotAxis& axis, int top, int height,
                     const std::vector<std::optional<cv::Scalar>>& colours) {
  for (size_t i = 0; i < colours.size(); ++i) {
    if (!colours[i]) continue;
    const int x0 = axis.x(static_cast<double>(i));
    const int x1 = std::max(axis.x(static_cast<double>(i + 1)) - 1, x0);
    cv::rectangle(canvas, {x0, top}, {x1, top + height}, *colours[i], cv::FILLED);
  }
}

cv::Scalar decision_colour(bool obstacle) {
  return obstacle ? kObstacleRed : kClearGreen;
}

int decision_banner_height(double scale) {
  return scaled(34, scale);
}

void draw_decision_banner(cv::Mat& image, const DecisionView& view, double scale,
                          const std::string& note) {
  cv::rectangle(image, cv::Rect(0, 0, image.cols, decision_banner_height(scale)), kInkBlack,
                cv::FILLED);
  std::string first =
      fmt::format("#{} {} {:.2f}", view.frame, view.agent.value_or("none"), view.confidence);
  if (view.ttc_s) first += fmt::format("  TTC {:.1f} s", *view.ttc_s);
  if (view.distance_m) first += fmt::format("  {:.1f} m", *view.distance_m);
  const int thickness = scale >= 2.0 ? 2 : 1;
  put_text(image, first, {scaled(4, scale), scaled(14, scale)}, 0.4 * scale, kInkWhite, thickness);
  const std::string answer = !view.known ? "unknown" : view.obstacle ? "OBSTACLE" : "clear";
  put_text(image, answer, {scaled(4, scale), scaled(29, scale)}, 0.45 * scale,
           view.known ? decision_colour(view.obstacle) : kUnknownGray, thickness);
  if (!note.empty()) {
    put_text(image, note, {scaled(110, scale), scaled(29, scale)}, 0.4 * scale, kInkWhite,
             thickness);
  }
}

namespace {

cv::Scalar free_space_colour(float metres) {
  if (!(metres >= 4.0F)) {
    if (metres < 1.0F) return kObstacleRed;
    return metres < 2.0F ? kNearOrange : kMiddleYellow;
  }
  return kClearGreen;
}

// The boundary of the agent drawn along the bottom edge of `image`.
void draw_free_space(cv::Mat& image, const std::vector<float>& bins, const cv::Scalar& outline,
                     double line_scale) {
  const int height = scaled(7, line_scale);
  const int top = image.rows - height;
  const auto count = static_cast<int>(bins.size());
  for (int i = 0; i < count; ++i) {
    const int left = i * image.cols / count;
    const int right = (i + 1) * image.cols / count;
    const cv::Rect cell(left, top, std::max(1, right - left), height);
    cv::rectangle(image, cell, free_space_colour(bins[static_cast<size_t>(i)]), cv::FILLED);
    cv::rectangle(image, cell, outline, 1);
  }
}

}  // namespace

void draw_agent_marks(cv::Mat& image, const DecisionView& view, AgentMarks which,
                      double pixel_scale, double line_scale) {
  const AgentView* boundary = nullptr;
  for (size_t i = 0; i < view.agents.size(); ++i) {
    const AgentView& agent = view.agents[i];
    if (agent.free_space_m.empty()) continue;
    if (view.agent == agent.id || (boundary == nullptr && which == AgentMarks::every_agent)) {
      boundary = &agent;
    }
  }
  if (boundary != nullptr) {
    const auto index = static_cast<size_t>(boundary - view.agents.data());
    draw_free_space(image, boundary->free_space_m, agent_colour(index), line_scale);
  }
  for (size_t i = 0; i < view.agents.size(); ++i) {
    const AgentView& agent = view.agents[i];
    const bool chosen = view.agent == agent.id;
    if (which == AgentMarks::chosen_only && !chosen) continue;
    const cv::Scalar colour = agent_colour(i);
    if (agent.region) {
      const cv::Rect& r = *agent.region;
      const cv::Rect drawn(static_cast<int>(r.x * pixel_scale), static_cast<int>(r.y * pixel_scale),
                           static_cast<int>(r.width * pixel_scale),
                           static_cast<int>(r.height * pixel_scale));
      cv::rectangle(image, drawn, colour, scaled(chosen ? 2 : 1, line_scale));
    }
    if (agent.focus_of_expansion) {
      const cv::Point2d& foe = *agent.focus_of_expansion;
      // Far outside the picture (a pure translation puts it at infinity) says nothing.
      if (!(std::abs(foe.x) < 1e6 && std::abs(foe.y) < 1e6)) continue;
      const cv::Point at = scaled_point(foe, pixel_scale);
      if (!cv::Rect(0, 0, image.cols, image.rows).contains(at)) continue;
      const int arm = scaled(7, line_scale);
      const int width = scaled(chosen ? 2 : 1, line_scale);
      cv::circle(image, at, arm, colour, width, cv::LINE_AA);
      cv::line(image, at - cv::Point(arm * 2, 0), at + cv::Point(arm * 2, 0), colour, width,
               cv::LINE_AA);
      cv::line(image, at - cv::Point(0, arm * 2), at + cv::Point(0, arm * 2), colour, width,
               cv::LINE_AA);
    }
  }
}

}  // namespace monocle
