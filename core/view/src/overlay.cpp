#include "monocle/view/overlay.hpp"

#include "media_pictures.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/view/drawing.hpp"
#include "monocle/view/palette.hpp"

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace monocle {
namespace {

constexpr double kHistorySeconds = 5.0;
constexpr double kAssumedFps = 30.0;  // live sources and files without a rate

// 1 for frames 320 pixels wide; the lettering grows with the picture.
double layout_scale(int width) {
  return std::clamp(width / 320.0, 1.0, 4.0);
}

int even(int value) {
  return value + (value % 2);
}

int panel_height(const cv::Mat& image, double scale) {
  return std::max(static_cast<int>(std::lround(72 * scale)), image.rows / 4);
}

// The panel below the frame: for the last seconds, the decision (a strip,
// red obstacle, green clear), the chosen agent (a strip in its colour) and
// every agent's confidence (lines, 0 at the bottom, 1 at the top); a legend
// with each agent's current confidence on the right.
void draw_panel(cv::Mat& panel, const DecisionView& view, const ConfidenceHistory& history,
                double history_seconds, double scale) {
  panel.setTo(cv::Scalar::all(255));
  const auto px = [scale](double value) { return static_cast<int>(std::lround(value * scale)); };
  const double font = 0.34 * scale;
  int legend_width = 0;
  for (const AgentView& agent : view.agents) {
    int baseline = 0;
    const cv::Size size =
        cv::getTextSize(agent.id + " 0.00", cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline);
    legend_width = std::max(legend_width, size.width);
  }
  legend_width = std::min(legend_width + px(22), panel.cols / 2);
  const int left = px(6);
  const int right = panel.cols - legend_width - px(6);
  const int strip = px(5);
  const int decided_top = px(4);
  const int chosen_top = decided_top + strip + px(2);
  const int lines_top = chosen_top + strip + px(6);
  const int lines_bottom = panel.rows - px(14);
  const SlotAxis axis{
      cv::Rect(left, lines_top, std::max(right - left, 1), std::max(lines_bottom - lines_top, 1)),
      history.capacity()};

  for (const double level : {0.0, 0.5, 1.0}) {
    cv::line(panel, {axis.area.x, axis.y(level)}, {axis.area.x + axis.area.width, axis.y(level)},
             kGridGrey);
  }
  // The newest frame is at the right edge; a history not yet full starts later.
  const auto& entries = history.entries();
  const size_t offset = history.capacity() - std::min(history.capacity(), entries.size());
  std::vector<std::optional<cv::Scalar>> decided(history.capacity());
  std::vector<std::optional<cv::Scalar>> chosen(history.capacity());
  std::vector<ConfidenceSeries> series(view.agents.size());
  for (size_t a = 0; a < series.size(); ++a) series[a].colour = agent_colour(a);
  for (size_t i = 0; i < entries.size(); ++i) {
    const ConfidenceHistory::Entry& entry = entries[i];
    const size_t slot = offset + i;
    decided[slot] = decision_colour(entry.obstacle);
    if (entry.chosen >= 0) chosen[slot] = agent_colour(static_cast<size_t>(entry.chosen));
    for (size_t a = 0; a < series.size() && a < entry.confidence.size(); ++a) {
      series[a].points.emplace_back(slot, entry.confidence[a]);
    }
  }
  draw_slot_cells(panel, axis, decided_top, strip, decided);
  draw_slot_cells(panel, axis, chosen_top, strip, chosen);
  draw_confidence_lines(panel, axis, series, std::max(1, px(1.5)));
  put_text(panel, fmt::format("confidence, last {:.0f} s", history_seconds),
           {left, panel.rows - px(3)}, font, kInkBlack);

  int y = lines_top + px(8);
  const int legend_left = right + px(6);
  for (size_t a = 0; a < view.agents.size(); ++a, y += px(13)) {
    const AgentView& agent = view.agents[a];
    const bool is_chosen = view.agent == agent.id;
    cv::line(panel, {legend_left, y - px(3)}, {legend_left + px(12), y - px(3)}, agent_colour(a),
             std::max(1, px(is_chosen ? 3 : 2)));
    put_text(panel, fmt::format("{} {:.2f}", agent.id, agent.confidence), {legend_left + px(16), y},
             font, kInkBlack, is_chosen && scale >= 2.0 ? 2 : 1);
  }
}

}  // namespace

ConfidenceHistory::ConfidenceHistory(size_t capacity) : capacity_(std::max<size_t>(capacity, 2)) {}

void ConfidenceHistory::add(const DecisionView& view) {
  Entry entry;
  entry.obstacle = view.obstacle;
  for (size_t a = 0; a < view.agents.size(); ++a) {
    entry.confidence.push_back(view.agents[a].confidence);
    if (view.agent == view.agents[a].id) entry.chosen = static_cast<int>(a);
  }
  if (entries_.size() == capacity_) entries_.pop_front();
  entries_.push_back(std::move(entry));
}

size_t overlay_history_frames(double fps) {
  const double rate = fps > 0.0 && std::isfinite(fps) ? fps : kAssumedFps;
  return static_cast<size_t>(std::clamp(std::lround(rate * kHistorySeconds), 10L, 1000L));
}

void draw_overlay(const cv::Mat& image, const DecisionView& view, const ConfidenceHistory& history,
                  double history_seconds, cv::Mat& out) {
  const double scale = layout_scale(image.cols);
  const int width = even(image.cols);
  const int height = even(image.rows + panel_height(image, scale));
  out.create(height, width, CV_8UC3);
  if (width != image.cols) out.col(width - 1).setTo(cv::Scalar::all(0));
  cv::Mat picture = out(cv::Rect(0, 0, image.cols, image.rows));
  if (image.channels() == 1) {
    cv::cvtColor(image, picture, cv::COLOR_GRAY2BGR);
  } else {
    image.copyTo(picture);
  }
  draw_agent_marks(picture, view, AgentMarks::every_agent, 1.0, scale);
  draw_decision_banner(picture, view, scale, fmt::format("{:.2f} s", view.t));
  cv::Mat panel = out(cv::Rect(0, image.rows, width, height - image.rows));
  draw_panel(panel, view, history, history_seconds, scale);
}

struct OverlayVideo::State {
  std::filesystem::path file;
  int fourcc = 0;
  double fps = kAssumedFps;
  std::unique_ptr<view_detail::VideoFileWriter> writer;
  cv::Size size;
  ConfidenceHistory history{overlay_history_frames(kAssumedFps)};
  cv::Mat drawn;
  cv::Mat resized;
  uint64_t frames = 0;
};

namespace {

// cv::VideoWriter::fourcc, without linking videoio for it.
constexpr int fourcc(char a, char b, char c, char d) {
  return static_cast<int>(static_cast<unsigned char>(a) | (static_cast<unsigned char>(b) << 8U) |
                          (static_cast<unsigned char>(c) << 16U) |
                          (static_cast<unsigned>(static_cast<unsigned char>(d)) << 24U));
}

int fourcc_for(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".mp4") return fourcc('m', 'p', '4', 'v');
  if (extension == ".avi") return fourcc('M', 'J', 'P', 'G');
  throw InputError({Diagnostic{file, {}, "--overlay: the file must end in .mp4 or .avi"}});
}

}  // namespace

OverlayVideo::OverlayVideo(std::filesystem::path file, double fps)
    : state_(std::make_unique<State>()) {
  State& state = *state_;
  state.file = std::move(file);
  state.fourcc = fourcc_for(state.file);
  if (fps > 0.0 && std::isfinite(fps)) state.fps = fps;
  state.history = ConfidenceHistory(overlay_history_frames(state.fps));
  // A trial open now, so a folder that does not exist or cannot be written
  // stops the run before the first frame rather than after it.
  state.writer = view_detail::media_pictures().video_writer();
  const std::unique_ptr<view_detail::VideoFileWriter> trial =
      view_detail::media_pictures().video_writer();
  if (!trial->open(state.file, state.fourcc, state.fps, cv::Size(64, 64))) {
    throw InputError({Diagnostic{state.file,
                                 {},
                                 "--overlay: cannot write a video here (FFmpeg); check that "
                                 "the folder exists and is writable"}});
  }
  trial->release();
  std::error_code ignored;
  std::filesystem::remove(state.file, ignored);
}

OverlayVideo::~OverlayVideo() {
  if (state_ && state_->writer && state_->writer->is_open()) state_->writer->release();
}

void OverlayVideo::write(const cv::Mat& image, const FrameRecord& record) {
  State& state = *state_;
  const DecisionView view = decision_view_of(record);
  state.history.add(view);
  draw_overlay(image, view, state.history,
               static_cast<double>(state.history.capacity()) / state.fps, state.drawn);
  if (!state.writer->is_open()) {
    state.size = state.drawn.size();
    if (!state.writer->open(state.file, state.fourcc, state.fps, state.size)) {
      throw std::runtime_error(state.file.string() + ": cannot open the overlay video for " +
                               std::to_string(state.size.width) + "x" +
                               std::to_string(state.size.height) + " frames");
    }
  }
  if (state.drawn.size() == state.size) {
    state.writer->write(state.drawn);
  } else {  // a live source that changed its size: keep the file's
    cv::resize(state.drawn, state.resized, state.size, 0, 0, cv::INTER_AREA);
    state.writer->write(state.resized);
  }
  ++state.frames;
}

std::optional<std::string> OverlayVideo::close() {
  State& state = *state_;
  if (!state.writer->is_open()) return std::nullopt;
  state.writer->release();
  const std::optional<double> written = view_detail::media_pictures().video_frames(state.file);
  const double count = written.value_or(0.0);
  if (!written || count + 0.5 < static_cast<double>(state.frames)) {
    return fmt::format(
        "{}: the overlay video holds {} of the {} frames written ({}); check the "
        "disk's free space and that nothing removed the file",
        state.file.string(), static_cast<int64_t>(count), state.frames,
        written ? "cut short" : "it cannot be read back");
  }
  return std::nullopt;
}

uint64_t OverlayVideo::frames() const noexcept {
  return state_->frames;
}

const std::filesystem::path& OverlayVideo::file() const noexcept {
  return state_->file;
}

}  // namespace monocle
