// Strict reading of yaml-cpp nodes for the ontology: every accessor checks
// the value's type and range and records a Diagnostic (1-based file:line:col)
// instead of throwing, so one pass reports every problem in the file.
// Nodes are only ever read through const references: yaml-cpp's non-const
// operator[] inserts the key it looks up.
#ifndef MONOCLE_ONTOLOGY_SRC_ONTOLOGY_YAML_HPP
#define MONOCLE_ONTOLOGY_SRC_ONTOLOGY_YAML_HPP

#include "monocle/base/diagnostics.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace monocle::ontology_yaml {

// yaml-cpp marks are 0-based (and -1 when unknown); diagnostics are 1-based.
SourceMark to_source_mark(const YAML::Mark& mark) noexcept;

// Names the mapping a key belongs to, for messages. An empty name is the
// document's top level.
struct Scope {
  std::string name;  // "section 'host'", "agent 'optical_flow'"

  // "'threads' in section 'host'", or "'version'" at the top level.
  [[nodiscard]] std::string key_phrase(std::string_view key) const;
  // "in section 'host'", or "at the top level".
  [[nodiscard]] std::string location() const;
};

struct Entry {
  std::string key;
  YAML::Node value;
  SourceMark key_mark;
  // Where the value is; the key's mark when the value is empty, because
  // yaml-cpp places an empty value's mark at the next token (often the next line).
  SourceMark value_mark;
};

// How a value reads in a message: "100", "'heavy'", "the quoted string '5'",
// "a mapping", "a list", "nothing".
std::string describe(const YAML::Node& node);

// True when the scalar may stand for a bool or a number: written plain, or
// tagged !!int / !!float / !!bool. Quoted scalars are strings.
bool may_be_typed_scalar(const YAML::Node& node);

// Refuses, before the document is loaded, what no configuration file needs
// and what could make loading expensive or hide part of the file: a second
// YAML document ('---'), aliases ('*name'), and nesting deeper than
// kMaxNesting. `what` names the file in messages ("an ontology"). Throws
// InputError with the place (and for a syntax error, yaml-cpp's message).
inline constexpr int kMaxNesting = 32;
void check_document_shape(const std::string& text, const std::filesystem::path& file,
                          std::string_view what);

class Reader {
 public:
  explicit Reader(std::filesystem::path file);

  void error(SourceMark mark, std::string message);

  // The entries of `mapping` in file order. Reports non-scalar keys and
  // duplicate keys (only the first occurrence is returned). A null node (an
  // empty section) has no entries.
  std::vector<Entry> entries(const YAML::Node& mapping, const Scope& scope);

  // Same, and reports every key not among `valid_keys`, listing them.
  std::vector<Entry> entries(const YAML::Node& mapping, const Scope& scope,
                             std::span<const std::string_view> valid_keys);

  // Reports (at `mark`) that `what` must be a mapping unless `node` is one or
  // is empty. Returns whether its entries can be read.
  bool expect_mapping(const YAML::Node& node, SourceMark mark, std::string_view what,
                      std::span<const std::string_view> valid_keys);

  std::optional<bool> read_bool(const Entry& entry, const Scope& scope);
  std::optional<int> read_int(const Entry& entry, const Scope& scope, int min, int max);
  std::optional<double> read_number(const Entry& entry, const Scope& scope, double min, double max);
  std::optional<std::string> read_choice(const Entry& entry, const Scope& scope,
                                         std::span<const std::string_view> choices);
  // Any non-empty scalar, as written.
  std::optional<std::string> read_text(const Entry& entry, const Scope& scope);

  [[nodiscard]] bool has_errors() const noexcept { return !diagnostics_.empty(); }
  [[nodiscard]] size_t error_count() const noexcept { return diagnostics_.size(); }
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }

  // The diagnostics in file order (line, then column).
  [[nodiscard]] Diagnostics take_diagnostics();

 private:
  std::filesystem::path file_;
  Diagnostics diagnostics_;
};

}  // namespace monocle::ontology_yaml

#endif
