#include "ontology_text.hpp"

#include "monocle/base/diagnostics.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

namespace monocle::ontology_text {
namespace {

// from_chars does not accept a leading '+', which YAML allows.
std::string_view without_plus(std::string_view text) noexcept {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  return text;
}

template <typename Items>
std::string join_items(const Items& items) {
  std::string joined;
  for (const auto& item : items) {
    if (!joined.empty()) joined += ", ";
    joined += item;
  }
  return joined;
}

}  // namespace

std::optional<bool> parse_bool(std::string_view text) noexcept {
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  return std::nullopt;
}

std::optional<long long> parse_integer(std::string_view text) noexcept {
  const std::string_view digits = without_plus(text);
  long long value = 0;
  const char* const end = digits.data() + digits.size();
  const auto [stopped_at, error] = std::from_chars(digits.data(), end, value);
  if (error != std::errc() || stopped_at != end || digits.empty()) return std::nullopt;
  return value;
}

std::optional<double> parse_number(std::string_view text) noexcept {
  const std::string_view digits = without_plus(text);
  double value = 0.0;
  const char* const end = digits.data() + digits.size();
  const auto [stopped_at, error] = std::from_chars(digits.data(), end, value);
  // from_chars also reads "inf" and "nan"; neither is a usable setting.
  if (error != std::errc() || stopped_at != end || digits.empty() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::string format_number(double value) {
  std::array<char, 64> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (error != std::errc()) return "?";
  return {buffer.data(), end};
}

std::string in_quotes(std::string_view text) {
  return quote_input(text);  // a long scalar is cut, not echoed whole
}

std::string join(std::span<const std::string> items) {
  return join_items(items);
}
std::string join(std::span<const std::string_view> items) {
  return join_items(items);
}

bool is_identifier(std::string_view text) noexcept {
  if (text.empty()) return false;
  return std::ranges::all_of(text, [](const char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

}  // namespace monocle::ontology_text
