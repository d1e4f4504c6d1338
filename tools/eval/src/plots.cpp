#include "monocle/eval/plots.hpp"

#include "monocle/base/diagnostics.hpp"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>

namespace monocle {
namespace {

const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kGrid(220, 220, 220);
const cv::Scalar kTruthShade(200, 200, 255);  // light red (BGR)
const cv::Scalar kUnlabelledShade(235, 235, 235);
const cv::Scalar kObstacle(40, 40, 220);
const cv::Scalar kClear(60, 170, 60);

constexpr int kWidth = 860;
constexpr int kHeight = 380;
constexpr int kLeft = 52;
constexpr int kRight = 190;  // legend column
constexpr int kTop = 34;
constexpr int kPlotBottom = 270;
constexpr int kStripHeight = 14;

void text(cv::Mat& canvas, const std::string& s, cv::Point at, double scale = 0.42,
          const cv::Scalar& colour = kBlack, int thickness = 1) {
  cv::putText(canvas, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thickness, cv::LINE_AA);
}

std::optional<bool> truth_at(const std::vector<FrameLabel>& labels, uint64_t frame) {
  return frame < labels.size() ? labels[frame].obstacle : std::nullopt;
}

}  // namespace

cv::Scalar agent_colour(size_t index) {
  static const std::array<cv::Scalar, 6> palette{
      cv::Scalar(200, 110, 20), cv::Scalar(30, 140, 240), cv::Scalar(60, 160, 40),
      cv::Scalar(160, 60, 170), cv::Scalar(40, 40, 200),  cv::Scalar(120, 120, 120)};
  return palette[index % palette.size()];
}

cv::Mat draw_confidence_plot(const std::string& title, const std::vector<FrameTrace>& trace,
                             const std::vector<FrameLabel>& labels,
                             const std::vector<std::string>& agent_ids) {
  cv::Mat canvas(kHeight, kWidth, CV_8UC3, cv::Scalar::all(255));
  const int plot_right = kWidth - kRight;
  const int plot_width = plot_right - kLeft;
  const int plot_height = kPlotBottom - kTop;
  const size_t frames = std::max<size_t>(trace.size(), 1);
  const auto x_of = [&](double frame) {
    return kLeft + static_cast<int>(frame * plot_width / static_cast<double>(frames));
  };
  const auto y_of = [&](double confidence) {
    return kPlotBottom - static_cast<int>(std::clamp(confidence, 0.0, 1.0) * plot_height);
  };
  // Ground truth behind everything: obstacle frames red, unlabelled grey.
  for (size_t i = 0; i < trace.size(); ++i) {
    const auto truth = truth_at(labels, trace[i].frame);
    if (truth.has_value() && !*truth) continue;
    cv::rectangle(canvas, cv::Point(x_of(static_cast<double>(i)), kTop),
                  cv::Point(x_of(static_cast<double>(i + 1)), kPlotBottom),
                  truth.has_value() ? kTruthShade : kUnlabelledShade, cv::FILLED);
  }
  for (int tick = 0; tick <= 4; ++tick) {
    const double value = tick / 4.0;
    cv::line(canvas, {kLeft, y_of(value)}, {plot_right, y_of(value)}, kGrid);
    text(canvas, fmt::format("{:.2f}", value), {6, y_of(value) + 4}, 0.38);
  }
  const size_t step = std::max<size_t>(1, frames / 8);
  for (size_t frame = 0; frame < frames; frame += step) {
    const int x = x_of(static_cast<double>(frame));
    cv::line(canvas, {x, kPlotBottom}, {x, kPlotBottom + 4}, kBlack);
    text(canvas, std::to_string(trace.empty() ? frame : trace[frame].frame),
         {x - 8, kPlotBottom + 16}, 0.36);
  }
  cv::rectangle(canvas, {kLeft, kTop}, {plot_right, kPlotBottom}, kBlack);
  for (size_t a = 0; a < agent_ids.size(); ++a) {
    std::vector<cv::Point> points;
    for (size_t i = 0; i < trace.size(); ++i) {
      const auto it = trace[i].agents.find(agent_ids[a]);
      if (it == trace[i].agents.end()) continue;
      points.emplace_back(x_of(static_cast<double>(i) + 0.5), y_of(it->second.confidence));
    }
    if (points.size() > 1) cv::polylines(canvas, points, false, agent_colour(a), 2, cv::LINE_AA);
  }
  // Strips: chosen agent, system answer, truth.
  const int chosen_y = kPlotBottom + 24;
  const int answer_y = chosen_y + kStripHeight + 4;
  const int truth_y = answer_y + kStripHeight + 4;
  for (size_t i = 0; i < trace.size(); ++i) {
    const int x0 = x_of(static_cast<double>(i));
    const int x1 = std::max(x_of(static_cast<double>(i + 1)) - 1, x0);
    if (trace[i].agent) {
      const auto found = std::find(agent_ids.begin(), agent_ids.end(), *trace[i].agent);
      cv::rectangle(canvas, {x0, chosen_y}, {x1, chosen_y + kStripHeight},
                    agent_colour(static_cast<size_t>(found - agent_ids.begin())), cv::FILLED);
    }
    cv::rectangle(canvas, {x0, answer_y}, {x1, answer_y + kStripHeight},
                  trace[i].obstacle ? kObstacle : kClear, cv::FILLED);
    const auto truth = truth_at(labels, trace[i].frame);
    cv::rectangle(canvas, {x0, truth_y}, {x1, truth_y + kStripHeight},
                  !truth ? kUnlabelledShade : (*truth ? kObstacle : kClear), cv::FILLED);
  }
  text(canvas, "chosen", {plot_right + 6, chosen_y + 11}, 0.38);
  text(canvas, "system", {plot_right + 6, answer_y + 11}, 0.38);
  text(canvas, "truth", {plot_right + 6, truth_y + 11}, 0.38);
  text(canvas, "frame", {kLeft + plot_width / 2 - 20, kHeight - 6}, 0.4);
  text(canvas, title, {kLeft, 22}, 0.55, kBlack, 1);
  text(canvas, "confidence", {kLeft + plot_width - 80, 22}, 0.4);
  // Legend.
  int y = kTop + 10;
  for (size_t a = 0; a < agent_ids.size(); ++a, y += 20) {
    cv::line(canvas, {plot_right + 10, y}, {plot_right + 34, y}, agent_colour(a), 3);
    text(canvas, agent_ids[a], {plot_right + 40, y + 4}, 0.4);
  }
  cv::rectangle(canvas, {plot_right + 10, y - 6}, {plot_right + 34, y + 6}, kTruthShade,
                cv::FILLED);
  text(canvas, "truth: obstacle", {plot_right + 40, y + 4}, 0.4);
  y += 20;
  cv::rectangle(canvas, {plot_right + 10, y - 6}, {plot_right + 34, y + 6}, kObstacle, cv::FILLED);
  text(canvas, "obstacle", {plot_right + 40, y + 4}, 0.4);
  y += 20;
  cv::rectangle(canvas, {plot_right + 10, y - 6}, {plot_right + 34, y + 6}, kClear, cv::FILLED);
  text(canvas, "clear", {plot_right + 40, y + 4}, 0.4);
  y += 20;
  cv::rectangle(canvas, {plot_right + 10, y - 6}, {plot_right + 34, y + 6}, kUnlabelledShade,
                cv::FILLED);
  text(canvas, "unlabelled", {plot_right + 40, y + 4}, 0.4);
  return canvas;
}

cv::Mat draw_contact_sheet(const SourceOptions& source, const std::vector<FrameTrace>& trace,
                           const std::vector<FrameLabel>& labels, int count) {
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
    if (decision.agent) {
      const auto agent = decision.agents.find(*decision.agent);
      if (agent != decision.agents.end() && agent->second.region) {
        const auto& r = *agent->second.region;
        cv::rectangle(tile,
                      cv::Rect(static_cast<int>(r[0] * scale), static_cast<int>(r[1] * scale),
                               static_cast<int>(r[2] * scale), static_cast<int>(r[3] * scale)),
                      cv::Scalar(0, 255, 255), 2);
      }
    }
    const auto truth = truth_at(labels, decision.frame);
    cv::rectangle(tile, cv::Rect(0, 0, tile.cols, 34), cv::Scalar::all(0), cv::FILLED);
    text(tile,
         fmt::format("#{} {} {:.2f}", decision.frame, decision.agent.value_or("none"),
                     decision.confidence),
         {4, 14}, 0.4, cv::Scalar::all(255));
    text(tile, decision.obstacle ? "OBSTACLE" : "clear", {4, 29}, 0.45,
         decision.obstacle ? kObstacle : kClear, 1);
    text(tile, !truth ? "truth: -" : (*truth ? "truth: obstacle" : "truth: clear"), {110, 29}, 0.4,
         cv::Scalar::all(255));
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

}  // namespace monocle
