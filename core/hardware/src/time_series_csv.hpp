// Sidecar CSV files of timed samples (IMU orientation, odometry speed): a
// header "t,<columns>", then one row per sample, t in seconds from the first
// frame, non-decreasing. Every problem is reported at once with file:line:col.
#ifndef MONOCLE_HARDWARE_SRC_TIME_SERIES_CSV_HPP
#define MONOCLE_HARDWARE_SRC_TIME_SERIES_CSV_HPP

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace monocle::time_series_csv {

// One value column after t.
struct Column {
  std::string_view name;
  double min;
  double max;
  std::string_view range_help;  // appended when out of range: "(0 = level, ...); is it in degrees?"
};

// What the file is, for messages.
struct Format {
  std::string_view what;         // "IMU", "odometry"
  std::string_view option;       // "--imu", "--odometry"
  std::string_view header_help;  // what the columns mean, for a wrong header
  std::span<const Column> columns;
};

struct Row {
  double t = 0.0;
  std::vector<double> values;  // one per column, in order
};

// Throws InputError listing every problem (at most 20).
std::vector<Row> read(const std::filesystem::path& file, const Format& format);

// Same, from the file's text (read() reads it with the sidecar checks, the
// fuzz harness hands it bytes); `file` names it in diagnostics.
std::vector<Row> parse(std::string_view content, const std::filesystem::path& file,
                       const Format& format);

// The value at `t` between samples sorted by `.t`, by `blend(before, after,
// fraction)`; clamped to the first/last sample outside the recorded range
// (and for NaN). `samples` must not be empty.
template <typename Sample, typename Value, typename Blend>
Value interpolate(const std::vector<Sample>& samples, double t, Value Sample::*value, Blend blend) {
  const Sample& first = samples.front();
  const Sample& last = samples.back();
  if (std::isnan(t) || t <= first.t) return first.*value;
  if (t >= last.t) return last.*value;
  // First sample strictly after t; the one before it is at or before t, so
  // the interval is never empty even with repeated timestamps.
  const auto after = std::upper_bound(samples.begin(), samples.end(), t,
                                      [](double when, const Sample& s) { return when < s.t; });
  const Sample& before = *(after - 1);
  const double fraction = (t - before.t) / (after->t - before.t);
  return blend(before.*value, (*after).*value, fraction);
}

}  // namespace monocle::time_series_csv

#endif
