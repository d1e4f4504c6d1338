#include "monocle/eval/plots.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/view/decision_view.hpp"
#include "monocle/view/drawing.hpp"
#include "monocle/view/palette.hpp"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace monocle {
namespace {

const cv::Scalar kTruthShade(200, 200, 255);  // light red (BGR)
const cv::Scalar kUnlabelledShade(235, 235, 235);

constexpr int kWidth = 860;
constexpr int kHeight = 380;
constexpr int kLeft = 52;
constexpr int kRight = 190;  // legend column
constexpr int kTop = 34;
constexpr int kPlotBottom = 270;
constexpr int kStripHeight = 14;

std::optional<bool> truth_at(const std::vector<FrameLabel>& labels, uint64_t frame) {
  return frame < labels.size() ? labels[frame].obstacle : std::nullopt;
}

size_t agent_index(const std::vector<std::string>& agent_ids, const std::string& id) {
  return static_cast<size_t>(std::find(agent_ids.begin(), agent_ids.end(), id) - agent_ids.begin());
}

// What the pictures draw of a decision read back from its line, agents in
// ontology order so that each keeps its colour.
DecisionView decision_view_of(const FrameTrace& frame, const std::vector<std::string>& agent_ids) {
  DecisionView view;
  view.frame = frame.frame;
  view.t = frame.t;
  view.known = frame.known;
  view.obstacle = frame.obstacle;
  view.agent = frame.agent;
  view.distance_m = frame.distance_m;
  view.confidence = frame.confidence;
  view.ttc_s = frame.ttc_s;
  for (const std::string& id : agent_ids) {
    AgentView agent;
    agent.id = id;
    if (const auto it = frame.agents.find(id); it != frame.agents.end()) {
      agent.confidence = it->second.confidence;
      agent.ran = it->second.ran;
      agent.obstacle = it->second.obstacle;
      if (it->second.region) {
        const auto& r = *it->second.region;
        agent.region = cv::Rect(r[0], r[1], r[2], r[3]);
      }
      if (it->second.foe)
        agent.focus_of_expansion = cv::Point2d((*it->second.foe)[0], (*it->second.foe)[1]);
      agent.free_space_m = it->second.free_space_m;
    }
    view.agents.push_back(std::move(agent));
  }
  return view;
}

}  // namespace

cv::Mat draw_confidence_plot(const std::string& title, const std::vector<FrameTrace>& trace,
                             const std::vector<FrameLabel>& labels,
                             const std::vector<std::string>& agent_ids) {
  cv::Mat canvas(kHeight, kWidth, CV_8UC3, cv::Scalar::all(255));
  const int plot_right = kWidth - kRight;
  const int plot_width = plot_right - kLeft;
  const size_t frames = std::max<size_t>(trace.size(), 1);
  const SlotAxis axis{cv::Rect(kLeft, kTop, plot_width, kPlotBottom - kTop), frames};
  // Ground truth behind everything: obstacle frames red, unlabelled grey.
  for (size_t i = 0; i < trace.size(); ++i) {
    const auto truth = truth_at(labels, trace[i].frame);
    if (truth.has_value() && !*truth) continue;
    cv::rectangle(canvas, cv::Point(axis.x(static_cast<double>(i)), kTop),
                  cv::Point(axis.x(static_cast<double>(i + 1)), kPlotBottom),
                  truth.has_value() ? kTruthShade : kUnlabelledShade, cv::FILLED);
  }
  for (int tick = 0; tick <= 4; ++tick) {
    const double value = tick / 4.0;
    cv::line(canvas, {kLeft, axis.y(value)}, {plot_right, axis.y(value)}, kGridGrey);
    put_text(canvas, fmt::format("{:.2f}", value), {6, axis.y(value) + 4}, 0.38);
  }
  const size_t step = std::max<size_t>(1, frames / 8);
  for (size_t frame = 0; frame < frames; frame += step) {
    const int x = axis.x(static_cast<double>(frame));
    cv::line(canvas, {x, kPlotBottom}, {x, kPlotBottom + 4}, kInkBlack);
    put_text(canvas, std::to_string(trace.empty() ? frame : trace[frame].frame),
             {x - 8, kPlotBottom + 16}, 0.36);
  }
  cv::rectangle(canvas, {kLeft, kTop}, {plot_right, kPlotBottom}, kInkBlack);
  std::vector<ConfidenceSeries> series(agent_ids.size());
  for (size_t a = 0; a < agent_ids.size(); ++a) {
    series[a].colour = agent_colour(a);
    for (size_t i = 0; i < trace.size(); ++i) {
      const auto it = trace[i].agents.find(agent_ids[a]);
      if (it != trace[i].agents.end()) series[a].points.emplace_back(i, it->second.confidence);
    }
  }
  draw_confidence_lines(canvas, axis, series, 2);
  // Strips: chosen agent, system answer, truth.
  const int chosen_y = kPlotBottom + 24;
  const int answer_y = chosen_y + kStripHeight + 4;
  const int truth_y = answer_y + kStripHeight + 4;
  std::vector<std::optional<cv::Scalar>> chosen(trace.size());
  std::vector<std::optional<cv::Scalar>> answer(trace.size());
  std::vector<std::optional<cv::Scalar>> truth(trace.size());
  for (size_t i = 0; i < trace.size(); ++i) {
    if (trace[i].agent) chosen[i] = agent_colour(agent_index(agent_ids, *trace[i].agent));
    answer[i] = decision_colour(trace[i].obstacle);
    const auto label = truth_at(labels, trace[i].frame);
    truth[i] = label ? decision_colour(*label) : kUnlabelledShade;
  }
  draw_slot_cells(canvas, axis, chosen_y, kStripHeight, chosen);
  draw_slot_cells(canvas, axis, answer_y, kStripHeight, answer);
  draw_slot_cells(canvas, axis, truth_y, kStripHeight, truth);
  put_text(canvas, "chosen", {plot_right + 6, chosen_y + 11}, 0.38);
  put_text(canvas, "system", {plot_right + 6, answer_y + 11}, 0.38);
  put_text(canvas, "truth", {plot_right + 6, truth_y + 11}, 0.38);
  put_text(canvas, "frame", {kLeft + plot_width / 2 - 20, kHeight - 6}, 0.4);
  put_text(canvas, title, {kLeft, 22}, 0.55, kInkBlack, 1);
  put_text(canvas, "confidence", {kLeft + plot_width - 80, 22}, 0.4);
  // Legend.
  int y = kTop + 10;
  for (size_t a = 0; a < agent_ids.size(); ++a, y += 20) {
    cv::line(canvas, {plot_right + 10, y}, {plot_right + 34, y}, agent_colour(a), 3);
    put_text(canvas, agent_ids[a], {plot_right + 40, y + 4}, 0.4);
  }
  const auto legend_box = [&](const cv::Scalar& colour, const std::string& label) {
    cv::rectangle(canvas, {plot_right + 10, y - 6}, {plot_right + 34, y + 6}, colour, cv::FILLED);
    put_text(canvas, label, {plot_right + 40, y + 4}, 0.4);
    y += 20;
  };
  legend_box(kTruthShade, "truth: obstacle");
  legend_box(kObstacleRed, "obstacle");
  legend_box(kClearGreen, "clear");
  legend_box(kUnlabelledShade, "unlabelled");
  return canvas;
}

cv::Mat draw_contact_sheet(const SourceOptions& source, const std::vector<FrameTrace>& trace,
                           const std::vector<FrameLabel>& labels,
                           const std::vector<std::string>& agent_ids, int count) {
  constexpr int kColumns = 4;
  constexpr int kTileWidth = 240;
  const size_t wanted =
      std::min<size_t>(static_cast<size_t>(std::max(count, 1)), std::max<size_t>(trace.size(), 1));
  std::vector<size_t> picks;  // indices into trace, evenly spread
  for (size_t k = 0; k < wanted; ++k) {
    picks.push_back(wanted == 1 ? 0 : k * (trace.size() - 1) / (wanted - 1));
  }
  std::unique_ptr<FrameSource> frames = open_frame_source(source);
  CapturedFrame captured;
  std::vector<cv::Mat> tiles;
  size_t next_pick = 0;
  while (next_pick < picks.size() && frames->next(captured)) {
    if (trace.empty() || captured.sequence != trace[picks[next_pick]].frame) continue;
    const FrameTrace& decision = trace[picks[next_pick]];
    cv::Mat colour;
    if (captured.image.channels() == 1) {
      cv::cvtColor(captured.image, colour, cv::COLOR_GRAY2BGR);
    } else {
      colour = captured.image.clone();
    }
    const double scale = kTileWidth / static_cast<double>(colour.cols);
    cv::Mat tile;
    cv::resize(colour, tile, cv::Size(), scale, scale, cv::INTER_AREA);
    const DecisionView view = decision_view_of(decision, agent_ids);
    draw_agent_marks(tile, view, AgentMarks::chosen_only, scale);
    const auto truth = truth_at(labels, decision.frame);
    draw_decision_banner(tile, view, 1.0,
                         !truth ? "truth: -" : (*truth ? "truth: obstacle" : "truth: clear"));
    tiles.push_back(tile);
    ++next_pick;
  }
  if (tiles.empty()) return {60, kTileWidth, CV_8UC3, cv::Scalar::all(255)};
  const int tile_height = tiles.front().rows;
  const int rows = (static_cast<int>(tiles.size()) + kColumns - 1) / kColumns;
  cv::Mat sheet(rows * (tile_height + 4), kColumns * (kTileWidth + 4), CV_8UC3,
                cv::Scalar::all(255));
  for (size_t i = 0; i < tiles.size(); ++i) {
    const int column = static_cast<int>(i) % kColumns;
    const int row = static_cast<int>(i) / kColumns;
    cv::Mat target = sheet(cv::Rect(column * (kTileWidth + 4), row * (tile_height + 4),
                                    tiles[i].cols, std::min(tiles[i].rows, tile_height)));
    tiles[i](cv::Rect(0, 0, target.cols, target.rows)).copyTo(target);
  }
  return sheet;
}

cv::Mat draw_reliability_diagram(const std::string& title, const CalibrationMetrics& calibration,
                                 const cv::Scalar& colour) {
  constexpr int kSide = 300;   // the square plot, pixels
  constexpr int kMargin = 50;  // left and top
  constexpr int kCounts = 60;  // the count strip below the plot
  cv::Mat canvas(kMargin + kSide + kCounts + 40, kMargin + kSide + 30, CV_8UC3,
                 cv::Scalar::all(255));
  const auto at = [&](double confidence, double share) {
    return cv::Point(kMargin + static_cast<int>(std::lround(confidence * kSide)),
                     kMargin + kSide - static_cast<int>(std::lround(share * kSide)));
  };
  cv::rectangle(canvas, at(0.0, 1.0), at(1.0, 0.0), kGridGrey, 1);
  cv::line(canvas, at(0.0, 0.0), at(1.0, 1.0), kGridGrey, 1, cv::LINE_AA);  // calibrated
  put_text(canvas, title, {kMargin, 20}, 0.45);
  const std::optional<double> error = calibration.expected_calibration_error();
  put_text(canvas,
           fmt::format("{} answers, calibration error {}, Brier {}", calibration.samples(),
                       error ? fmt::format("{:.3f}", *error) : "-",
                       calibration.brier() ? fmt::format("{:.3f}", *calibration.brier()) : "-"),
           {kMargin, 40}, 0.38);
  put_text(canvas, "share right", {kMargin + 4, kMargin + 14}, 0.35);
  put_text(canvas, "confidence", {kMargin + kSide / 2 - 30, kMargin + kSide + kCounts + 30}, 0.35);
  uint64_t largest = 1;
  for (const CalibrationBin& bin : calibration.bins) largest = std::max(largest, bin.count);
  const int bin_width = kSide / static_cast<int>(kCalibrationBins);
  std::optional<cv::Point> previous;
  for (size_t i = 0; i < kCalibrationBins; ++i) {
    const CalibrationBin& bin = calibration.bins[i];
    const int left = kMargin + static_cast<int>(i) * bin_width;
    const int height = static_cast<int>(std::lround(static_cast<double>(bin.count) /
                                                    static_cast<double>(largest) * (kCounts - 14)));
    const int base = kMargin + kSide + kCounts;
    cv::rectangle(canvas, cv::Rect(left + 2, base - height, bin_width - 4, std::max(height, 0)),
                  colour, cv::FILLED);
    if (bin.count == 0) continue;
    put_text(canvas, std::to_string(bin.count), {left + 2, base - height - 3}, 0.3);
    const auto count = static_cast<double>(bin.count);
    const cv::Point point = at(bin.confidence_sum / count, bin.right_sum / count);
    if (previous) cv::line(canvas, *previous, point, colour, 1, cv::LINE_AA);
    cv::circle(canvas, point, 4, colour, cv::FILLED, cv::LINE_AA);
    previous = point;
  }
  return canvas;
}

}  // namespace monocle
