// Timed-sample sidecar CSV: parsing with every problem reported at once.
#include "time_series_csv.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/base/input_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>

namespace monocle::time_series_csv {
namespace {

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

// A number as the file wrote it, cut (and quoted) only when it is long: a
// valid number may still be a million zeros.
std::string as_written(std::string_view text) {
  return text.size() <= kMaxQuotedChars ? std::string(text) : quote_input(text);
}

std::string format_range(double min, double max) {
  return fmt::format("{}..{}", min, max);  // shortest form: -90..90, 0..25.5
}

// The header line a file of `format` starts with: "t,<column>,...".
std::string header_of(const Format& format) {
  // Appended piece by piece: GCC 12 warns (-Wrestrict, falsely) on "," + name.
  std::string header = "t";
  for (const Column& column : format.columns) {
    header += ',';
    header += column.name;
  }
  return header;
}

class Parser {
 public:
  Parser(std::filesystem::path file, const Format& format)
      : file_(std::move(file)), format_(format), header_(header_of(format)) {}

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
    if (normalized != header_) {
      problem(line_number, 1,
              "expected the header '" + header_ + "', found " + quote_input(trim(line)) +
                  "; the first line must name the columns " + std::string(format_.header_help));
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
              std::string(name) + " is " + quote_input(field.text) +
                  ", not a finite number; write it as a decimal such as -12.5");
      return std::nullopt;
    }
    return value;
  }

  void row(std::string_view line, int line_number) {
    const std::vector<Field> fields = split_fields(line);
    if (fields.size() != format_.columns.size() + 1) {
      problem(line_number, 1,
              "expected " + std::to_string(format_.columns.size() + 1) + " values " + header_ +
                  ", found " + std::to_string(fields.size()));
      return;
    }
    const auto t = number(fields[0], "t", line_number);
    Row parsed;
    bool valid = t.has_value();
    for (size_t i = 0; i < format_.columns.size(); ++i) {
      const Column& column = format_.columns[i];
      const Field& field = fields[i + 1];
      const auto value = number(field, column.name, line_number);
      if (!value) {
        valid = false;
        continue;
      }
      if (*value < column.min || *value > column.max) {
        problem(line_number, field.column,
                std::string(column.name) + " " + as_written(field.text) + " is outside " +
                    format_range(column.min, column.max) + std::string(column.range_help));
        valid = false;
        continue;
      }
      parsed.values.push_back(*value);
    }
    if (!t) return;
    if (!rows_.empty() && *t < rows_.back().t) {
      problem(line_number, fields[0].column,
              "t goes backwards (" + as_written(fields[0].text) + " after " +
                  std::to_string(rows_.back().t) + " on line " + std::to_string(last_row_line_) +
                  "); rows must be sorted by time");
      return;
    }
    if (!valid) return;
    parsed.t = *t;
    rows_.push_back(std::move(parsed));
    last_row_line_ = line_number;
  }

  std::vector<Row> finish(int lines_read) {
    if (lines_read == 0) {
      problem(0, 0,
              "the file is empty; expected the header '" + header_ + "' and one row per " +
                  std::string(format_.what) + " sample");
    } else if (rows_.empty() && problems_.empty()) {
      problem(lines_read, 0, "no samples after the header; add at least one row " + header_);
    }
    if (!problems_.empty()) throw InputError(std::move(problems_));
    return std::move(rows_);
  }

 private:
  std::filesystem::path file_;
  const Format& format_;
  std::string header_;
  Diagnostics problems_;
  std::vector<Row> rows_;
  int last_row_line_ = 0;
};

}  // namespace

std::vector<Row> read(const std::filesystem::path& file, const Format& format) {
  return parse(read_input_file(file, format.what, format.option, kMaxSidecarBytes), file, format);
}

std::vector<Row> parse(std::string_view content, const std::filesystem::path& file,
                       const Format& format) {
  Parser parser(file, format);
  int line_number = 0;
  size_t start = 0;
  while (start < content.size()) {
    const size_t end = std::min(content.find('\n', start), content.size());
    std::string_view text = content.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (line_number == 1 && text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 BOM
    if (line_number == 1) {
      parser.header(text, line_number);
    } else if (!trim(text).empty()) {  // blank lines (often the last) carry nothing
      parser.row(text, line_number);
    }
  }
  return parser.finish(line_number);
}

}  // namespace monocle::time_series_csv
