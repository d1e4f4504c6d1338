// IMU sidecar CSV: parsing with every problem reported at once, and linear
// interpolation between samples.
#include "monocle/hardware/orientation_track.hpp"

#include "monocle/base/diagnostics.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace monocle {
namespace {

constexpr std::string_view expected_header = "t,pitch_deg,roll_deg";
// Enough to show a pattern without burying the first problem.
constexpr size_t max_reported_problems = 20;

std::string_view trim(std::string_view text) {
  constexpr std::string_view blanks = " \t\r\n\v\f";
  const size_t first = text.find_first_not_of(blanks);
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(blanks) - first + 1);
}

struct Field {
  std::string_view text;  // trimmed
  int column = 0;         // 1-based column of the field's first character
};

std::vector<Field> split_fields(std::string_view line) {
  std::vector<Field> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    const std::string_view raw = line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    const size_t leading = raw.find_first_not_of(" \t");
    const size_t offset = start + (leading == std::string_view::npos ? 0 : leading);
    fields.push_back({trim(raw), static_cast<int>(offset) + 1});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

class CsvParser {
 public:
  explicit CsvParser(std::filesystem::path file) : file_(std::move(file)) {}

  void problem(int line, int column, std::string message) {
    if (problems_.size() < max_reported_problems) {
      problems_.push_back({file_, {line, column}, std::move(message)});
    }
  }

  void header(std::string_view line, int line_number) {
    std::string normalized;
    for (const Field& field : split_fields(line)) {
      if (!normalized.empty()) normalized += ',';
      normalized += field.text;
    }
    if (normalized != expected_header) {
      problem(line_number, 1,
              "expected the header '" + std::string(expected_header) + "', found '" +
                  std::string(trim(line)) +
                  "'; the first line must name the columns t (seconds "
                  "from the first frame), pitch_deg and roll_deg");
    }
  }

  // Parses one number; reports and returns nullopt when it is not one.
  std::optional<double> number(const Field& field, std::string_view name, int line_number) {
    double value = 0.0;
    const char* begin = field.text.data();
    const char* end = begin + field.text.size();
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (field.text.empty() || error != std::errc{} || stop != end || !std::isfinite(value)) {
      problem(line_number, field.column,
              std::string(name) + " is '" + std::string(field.text) +
                  "', not a finite number; write it as a decimal such as -12.5");
      return std::nullopt;
    }
    return value;
  }

  void row(std::string_view line, int line_number) {
    const std::vector<Field> fields = split_fields(line);
    if (fields.size() != 3) {
      problem(line_number, 1,
              "expected 3 values t,pitch_deg,roll_deg, found " + std::to_string(fields.size()));
      return;
    }
    const auto t = number(fields[0], "t", line_number);
    const auto pitch = number(fields[1], "pitch_deg", line_number);
    const auto roll = number(fields[2], "roll_deg", line_number);
    if (!t || !pitch || !roll) return;

    bool in_range = true;
    if (std::abs(*pitch) > 90.0) {
      problem(line_number, fields[1].column,
              "pitch_deg " + std::string(fields[1].text) +
                  " is outside -90..90 (0 = level, -90 = straight down); is it in degrees?");
      in_range = false;
    }
    if (std::abs(*roll) > 180.0) {
      problem(
          line_number, fields[2].column,
          "roll_deg " + std::string(fields[2].text) + " is outside -180..180; is it in degrees?");
      in_range = false;
    }
    if (!samples_.empty() && *t < samples_.back().t) {
      problem(line_number, fields[0].column,
              "t goes backwards (" + std::string(fields[0].text) + " after " +
                  std::to_string(samples_.back().t) + " on line " +
                  std::to_string(last_sample_line_) + "); rows must be sorted by time");
      return;
    }
    if (!in_range) return;
    samples_.push_back({*t, Orientation{static_cast<float>(*pitch), static_cast<float>(*roll)}});
    last_sample_line_ = line_number;
  }

  OrientationTrack finish(int lines_read) {
    if (lines_read == 0) {
      problem(0, 0,
              "the file is empty; expected the header '" + std::string(expected_header) +
                  "' and one row per IMU sample");
    } else if (samples_.empty() && problems_.empty()) {
      problem(lines_read, 0,
              "no samples after the header; add at least one row t,pitch_deg,roll_deg");
    }
    if (!problems_.empty()) throw InputError(std::move(problems_));
    return OrientationTrack(std::move(samples_));
  }

 private:
  std::filesystem::path file_;
  Diagnostics problems_;
  std::vector<OrientationTrack::Sample> samples_;
  int last_sample_line_ = 0;
};

}  // namespace

OrientationTrack OrientationTrack::load(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);  // binary: CRLF is trimmed by hand
  if (!in) {
    const std::string reason = std::filesystem::exists(file) ? std::strerror(errno) : "not found";
    throw InputError({Diagnostic{
        file, {}, "cannot open IMU file (" + reason + "); check the path given to --imu"}});
  }
  CsvParser parser(file);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    std::string_view text = line;
    if (line_number == 1 && text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 BOM
    if (line_number == 1) {
      parser.header(text, line_number);
    } else if (!trim(text).empty()) {  // blank lines (often the last) carry nothing
      parser.row(text, line_number);
    }
  }
  return parser.finish(line_number);
}

OrientationTrack::OrientationTrack(std::vector<Sample> samples) : samples_(std::move(samples)) {
  if (samples_.empty()) throw std::invalid_argument("OrientationTrack needs at least one sample");
  const bool sorted = std::is_sorted(samples_.begin(), samples_.end(),
                                     [](const Sample& a, const Sample& b) { return a.t < b.t; });
  if (!sorted) throw std::invalid_argument("OrientationTrack samples must be sorted by t");
}

Orientation OrientationTrack::at(double t) const {
  const Sample& first = samples_.front();
  const Sample& last = samples_.back();
  if (std::isnan(t) || t <= first.t) return first.orientation;
  if (t >= last.t) return last.orientation;
  // First sample strictly after t; the one before it is at or before t, so
  // the interval is never empty even with repeated timestamps.
  const auto after = std::upper_bound(samples_.begin(), samples_.end(), t,
                                      [](double value, const Sample& s) { return value < s.t; });
  const Sample& before = *(after - 1);
  const double fraction = (t - before.t) / (after->t - before.t);
  const auto lerp = [fraction](float a, float b) {
    return static_cast<float>(a + (static_cast<double>(b) - a) * fraction);
  };
  return Orientation{lerp(before.orientation.pitch_deg, after->orientation.pitch_deg),
                     lerp(before.orientation.roll_deg, after->orientation.roll_deg)};
}

}  // namespace monocle
