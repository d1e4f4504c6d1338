#include "ontology_yaml.hpp"

#include "ontology_text.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <utility>

namespace monocle::ontology_yaml {
namespace {

using ontology_text::in_quotes;

std::string position_phrase(SourceMark mark) {
  return "line " + std::to_string(mark.line) + ", column " + std::to_string(mark.column);
}

std::string range_phrase(double min, double max) {
  return ontology_text::format_number(min) + ".." + ontology_text::format_number(max);
}

SourceMark value_mark_of(const YAML::Node& key, const YAML::Node& value) {
  return value.IsNull() ? to_source_mark(key.Mark()) : to_source_mark(value.Mark());
}

}  // namespace

SourceMark to_source_mark(const YAML::Mark& mark) noexcept {
  if (mark.is_null() || mark.line < 0 || mark.column < 0) return {};
  return SourceMark{mark.line + 1, mark.column + 1};
}

std::string Scope::key_phrase(std::string_view key) const {
  return name.empty() ? in_quotes(key) : in_quotes(key) + " in " + name;
}

std::string Scope::location() const {
  return name.empty() ? "at the top level" : "in " + name;
}

bool may_be_typed_scalar(const YAML::Node& node) {
  if (!node.IsScalar()) return false;
  const std::string& tag = node.Tag();
  return tag == "?" || tag == "tag:yaml.org,2002:int" || tag == "tag:yaml.org,2002:float" ||
         tag == "tag:yaml.org,2002:bool";
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a list";
  const std::string& text = node.Scalar();
  const bool looks_typed =
      ontology_text::parse_number(text).has_value() || ontology_text::parse_bool(text).has_value();
  if (!looks_typed) return in_quotes(text);
  // A quoted "5" is text in YAML; say so, or "must be a number, got 5" would puzzle.
  return may_be_typed_scalar(node) ? text : "the quoted string " + in_quotes(text);
}

Reader::Reader(std::filesystem::path file) : file_(std::move(file)) {}

void Reader::error(SourceMark mark, std::string message) {
  diagnostics_.push_back(Diagnostic{file_, mark, std::move(message)});
}

std::vector<Entry> Reader::entries(const YAML::Node& mapping, const Scope& scope) {
  std::vector<Entry> found;
  if (!mapping.IsMap()) return found;
  // yaml-cpp keeps duplicate keys in iteration order but lookups see only the
  // first, so a repeated key would otherwise be ignored without a word.
  std::map<std::string, SourceMark, std::less<>> first_seen;
  for (const auto& pair : mapping) {
    const YAML::Node& key = pair.first;
    const SourceMark key_mark = to_source_mark(key.Mark());
    if (!key.IsScalar()) {
      error(key_mark, "keys " + scope.location() + " must be plain names, got " + describe(key));
      continue;
    }
    const std::string& name = key.Scalar();
    const auto [earlier, inserted] = first_seen.emplace(name, key_mark);
    if (!inserted) {
      error(key_mark, "duplicate key " + in_quotes(name) + " " + scope.location() +
                          "; first set at " + position_phrase(earlier->second));
      continue;
    }
    found.push_back(Entry{name, pair.second, key_mark, value_mark_of(key, pair.second)});
  }
  return found;
}

std::vector<Entry> Reader::entries(const YAML::Node& mapping, const Scope& scope,
                                   std::span<const std::string_view> valid_keys) {
  std::vector<Entry> all = entries(mapping, scope);
  std::vector<Entry> found;
  found.reserve(all.size());
  for (Entry& entry : all) {
    if (std::find(valid_keys.begin(), valid_keys.end(), entry.key) != valid_keys.end()) {
      found.push_back(std::move(entry));
      continue;
    }
    error(entry.key_mark, "unknown key " + in_quotes(entry.key) + " " + scope.location() +
                              "; valid keys: " + ontology_text::join(valid_keys));
  }
  return found;
}

bool Reader::expect_mapping(const YAML::Node& node, SourceMark mark, std::string_view what,
                            std::span<const std::string_view> valid_keys) {
  if (node.IsMap() || node.IsNull()) return true;
  std::string message = std::string(what) + " must be a mapping";
  if (!valid_keys.empty()) message += " with keys " + ontology_text::join(valid_keys);
  error(mark, message + "; got " + describe(node));
  return false;
}

std::optional<bool> Reader::read_bool(const Entry& entry, const Scope& scope) {
  const std::optional<bool> value = may_be_typed_scalar(entry.value)
                                        ? ontology_text::parse_bool(entry.value.Scalar())
                                        : std::nullopt;
  if (!value) {
    error(entry.value_mark,
          scope.key_phrase(entry.key) + " must be true or false, got " + describe(entry.value));
  }
  return value;
}

std::optional<int> Reader::read_int(const Entry& entry, const Scope& scope, int min, int max) {
  const std::optional<long long> value = may_be_typed_scalar(entry.value)
                                             ? ontology_text::parse_integer(entry.value.Scalar())
                                             : std::nullopt;
  if (!value || *value < min || *value > max) {
    error(entry.value_mark, scope.key_phrase(entry.key) + " must be an integer in " +
                                range_phrase(min, max) + ", got " + describe(entry.value));
    return std::nullopt;
  }
  return static_cast<int>(*value);
}

std::optional<double> Reader::read_number(const Entry& entry, const Scope& scope, double min,
                                          double max) {
  const std::optional<double> value = may_be_typed_scalar(entry.value)
                                          ? ontology_text::parse_number(entry.value.Scalar())
                                          : std::nullopt;
  if (!value || *value < min || *value > max) {
    error(entry.value_mark, scope.key_phrase(entry.key) + " must be a number in " +
                                range_phrase(min, max) + ", got " + describe(entry.value));
    return std::nullopt;
  }
  return value;
}

std::optional<std::string> Reader::read_choice(const Entry& entry, const Scope& scope,
                                               std::span<const std::string_view> choices) {
  if (entry.value.IsScalar()) {
    const std::string& text = entry.value.Scalar();
    if (std::find(choices.begin(), choices.end(), text) != choices.end()) return text;
  }
  error(entry.value_mark, scope.key_phrase(entry.key) + " must be one of: " +
                              ontology_text::join(choices) + "; got " + describe(entry.value));
  return std::nullopt;
}

std::optional<std::string> Reader::read_text(const Entry& entry, const Scope& scope) {
  if (entry.value.IsScalar() && !entry.value.Scalar().empty()) return entry.value.Scalar();
  error(entry.value_mark,
        scope.key_phrase(entry.key) + " must be a non-empty string, got " + describe(entry.value));
  return std::nullopt;
}

Diagnostics Reader::take_diagnostics() {
  std::stable_sort(
      diagnostics_.begin(), diagnostics_.end(), [](const Diagnostic& a, const Diagnostic& b) {
        return std::pair(a.mark.line, a.mark.column) < std::pair(b.mark.line, b.mark.column);
      });
  return std::exchange(diagnostics_, {});
}

namespace {

// Stops the event parser at the first thing check_document_shape refuses.
struct ShapeProblem {
  YAML::Mark mark;
  std::string message;
};

class ShapeChecker final : public YAML::EventHandler {
 public:
  explicit ShapeChecker(std::string_view what) : what_(what) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) {
      throw ShapeProblem{mark, "a second YAML document starts here; " + std::string(what_) +
                                   " file is one document: remove the '---' and what follows, "
                                   "or merge it into the first"};
    }
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& /*mark*/, YAML::anchor_t /*anchor*/) override {}
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t /*anchor*/) override {
    throw ShapeProblem{mark, "YAML aliases (*name) are not allowed in " + std::string(what_) +
                                 " file; write the value out where it is used"};
  }
  void OnScalar(const YAML::Mark& /*mark*/, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                const std::string& /*value*/) override {}
  void OnSequenceStart(const YAML::Mark& mark, const std::string& /*tag*/,
                       YAML::anchor_t /*anchor*/, YAML::EmitterStyle::value /*style*/) override {
    enter(mark);
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                  YAML::EmitterStyle::value /*style*/) override {
    enter(mark);
  }
  void OnMapEnd() override { --depth_; }

 private:
  void enter(const YAML::Mark& mark) {
    if (++depth_ > kMaxNesting) {
      throw ShapeProblem{mark, "nesting deeper than " + std::to_string(kMaxNesting) + " levels; " +
                                   std::string(what_) +
                                   " file needs a handful at most: is it the right file?"};
    }
  }

  std::string_view what_;
  int documents_ = 0;
  int depth_ = 0;
};

}  // namespace

void check_document_shape(const std::string& text, const std::filesystem::path& file,
                          std::string_view what) {
  std::istringstream stream(text);
  YAML::Parser parser(stream);
  ShapeChecker checker(what);
  try {
    while (parser.HandleNextDocument(checker)) {
    }
  } catch (const ShapeProblem& problem) {
    throw InputError({Diagnostic{file, to_source_mark(problem.mark), problem.message}});
  } catch (const YAML::Exception& error) {
    throw InputError(
        {Diagnostic{file, to_source_mark(error.mark), "YAML syntax error: " + error.msg}});
  }
}

}  // namespace monocle::ontology_yaml
