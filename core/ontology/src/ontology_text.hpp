// Text helpers shared by the ontology parser and binder: strict literal
// parsing (YAML 1.2 core schema only, so "yes" or "0x10" are not silently
// taken as a bool or a number) and the formatting used in error messages.
#ifndef MONOCLE_ONTOLOGY_SRC_ONTOLOGY_TEXT_HPP
#define MONOCLE_ONTOLOGY_SRC_ONTOLOGY_TEXT_HPP

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace monocle::ontology_text {

// "true" / "false" (also True, TRUE, False, FALSE); nothing else.
std::optional<bool> parse_bool(std::string_view text) noexcept;

// A decimal integer literal with an optional sign, e.g. "-12", "+3".
std::optional<long long> parse_integer(std::string_view text) noexcept;

// A finite decimal number, e.g. "3", "-0.5", "1e-3".
std::optional<double> parse_number(std::string_view text) noexcept;

// Shortest text that reads back as `value`: 1 -> "1", 0.05 -> "0.05".
std::string format_number(double value);

// 'text' in single quotes, as messages name keys and values.
std::string in_quotes(std::string_view text);

// "a, b, c".
std::string join(std::span<const std::string> items);
std::string join(std::span<const std::string_view> items);

// "[a-z0-9_]+": the ABI's rule for agent ids and parameter keys.
bool is_identifier(std::string_view text) noexcept;

}  // namespace monocle::ontology_text

#endif
