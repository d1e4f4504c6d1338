#include "monocle/eval/labels.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/base/input_file.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>

namespace monocle {
namespace {

constexpr std::string_view kHeader = "frame,obstacle,distance_m,ttc_s";
constexpr uint64_t kMaxFrames = 10'000'000;  // guards against a typo allocating gigabytes

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) {
    text.remove_suffix(1);
  }
  return text;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

// Empty -> nullopt; "inf" -> +infinity; otherwise a number, or nullopt in `ok=false`.
std::optional<double> parse_number(std::string_view text, bool& ok) {
  ok = true;
  if (text.empty()) return std::nullopt;
  if (text == "inf" || text == "+inf" || text == "Inf")
    return std::numeric_limits<double>::infinity();
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  // from_chars also reads "nan" and "-inf": neither is a distance or a time
  // to contact ("inf", never, is the one infinity a label means).
  if (error != std::errc{} || end != text.data() + text.size() || !std::isfinite(value)) ok = false;
  return value;
}

}  // namespace

std::vector<FrameLabel> read_labels(const std::filesystem::path& file) {
  // Bounded and regular like every sidecar (base/input_file.hpp), so a wrong
  // path in a manifest can neither hang the evaluation nor fill its memory.
  return parse_labels(
      read_input_file(file, "labels", "the manifest's labels key", kMaxSidecarBytes), file);
}

std::vector<FrameLabel> parse_labels(std::string_view content, const std::filesystem::path& file) {
  std::istringstream in{std::string(content)};
  Diagnostics problems;
  const auto problem = [&](int line, std::string message) {
    problems.push_back(Diagnostic{file, SourceMark{line, 0}, std::move(message)});
  };
  std::vector<FrameLabel> labels;
  std::vector<bool> seen;
  std::string text;
  int line_number = 0;
  while (std::getline(in, text)) {
    ++line_number;
    const std::string_view line = trim(text);
    if (line_number == 1) {
      if (line != kHeader) {
        problem(1, "header must be '" + std::string(kHeader) + "', found " + quote_input(line));
        break;
      }
      continue;
    }
    if (line.empty()) continue;
    const auto fields = split_fields(line);
    if (fields.size() != 4) {
      problem(line_number, "expected 4 comma-separated fields (" + std::string(kHeader) +
                               "), found " + std::to_string(fields.size()));
      continue;
    }
    uint64_t frame = 0;
    const auto [end, error] =
        std::from_chars(fields[0].data(), fields[0].data() + fields[0].size(), frame);
    if (error != std::errc{} || end != fields[0].data() + fields[0].size() || frame >= kMaxFrames) {
      problem(line_number, "frame must be a whole number 0.." + std::to_string(kMaxFrames - 1) +
                               ", found " + quote_input(fields[0]));
      continue;
    }
    FrameLabel label;
    if (fields[1] == "1") {
      label.obstacle = true;
    } else if (fields[1] == "0") {
      label.obstacle = false;
    } else if (!fields[1].empty()) {
      problem(line_number, "obstacle must be 1, 0 or empty, found " + quote_input(fields[1]));
      continue;
    }
    bool distance_ok = true;
    bool ttc_ok = true;
    label.distance_m = parse_number(fields[2], distance_ok);
    label.ttc_s = parse_number(fields[3], ttc_ok);
    if (!distance_ok || !ttc_ok) {
      problem(line_number, std::string(!distance_ok ? "distance_m" : "ttc_s") +
                               " must be a number, 'inf' or empty");
      continue;
    }
    if (frame >= labels.size()) {
      labels.resize(frame + 1);
      seen.resize(frame + 1, false);
    }
    if (seen[frame]) {
      problem(line_number, "frame " + std::to_string(frame) + " is labelled twice");
      continue;
    }
    seen[frame] = true;
    labels[frame] = label;
  }
  if (line_number == 0)
    problem(1, "the file is empty; expected the header " + std::string(kHeader));
  if (!problems.empty()) throw InputError(std::move(problems));
  return labels;
}

size_t judge_by_danger_rule(std::vector<FrameLabel>& labels, const DangerSettings& danger) {
  size_t changed = 0;
  for (FrameLabel& label : labels) {
    const bool has_distance = label.distance_m.has_value() && !std::isnan(*label.distance_m);
    const bool has_ttc = label.ttc_s.has_value() && !std::isnan(*label.ttc_s);
    if (!has_distance && !has_ttc) continue;
    const bool near = has_distance && *label.distance_m < danger.distance_m;
    const bool soon =
        danger.ttc_s > 0.0 && has_ttc && *label.ttc_s >= 0.0 && *label.ttc_s < danger.ttc_s;
    const bool obstacle = near || soon;
    if (label.obstacle != obstacle) ++changed;
    label.obstacle = obstacle;
  }
  return changed;
}

}  // namespace monocle
