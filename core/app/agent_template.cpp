#include "agent_template.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace monocle::app {
namespace {

// C++20's keywords and alternative tokens, which a namespace cannot be
// named, and the namespaces the generated code itself uses (std, the SDK's
// monocle, the tests' test).
constexpr std::string_view kKeywords[] = {"alignas",       "alignof",     "and",
                                          "and_eq",        "asm",         "auto",
                                          "bitand",        "bitor",       "bool",
                                          "break",         "case",        "catch",
                                          "char",          "char8_t",     "char16_t",
                                          "char32_t",      "class",       "compl",
                                          "concept",       "const",       "consteval",
                                          "constexpr",     "constinit",   "const_cast",
                                          "continue",      "co_await",    "co_return",
                                          "co_yield",      "decltype",    "default",
                                          "delete",        "do",          "double",
                                          "dynamic_cast",  "else",        "enum",
                                          "explicit",      "export",      "extern",
                                          "false",         "float",       "for",
                                          "friend",        "goto",        "if",
                                          "inline",        "int",         "long",
                                          "mutable",       "namespace",   "new",
                                          "noexcept",      "not",         "not_eq",
                                          "nullptr",       "operator",    "or",
                                          "or_eq",         "private",     "protected",
                                          "public",        "register",    "reinterpret_cast",
                                          "requires",      "return",      "short",
                                          "signed",        "sizeof",      "static",
                                          "static_assert", "static_cast", "struct",
                                          "switch",        "template",    "this",
                                          "thread_local",  "throw",       "true",
                                          "try",           "typedef",     "typeid",
                                          "typename",      "union",       "unsigned",
                                          "using",         "virtual",     "void",
                                          "volatile",      "wchar_t",     "while",
                                          "xor",           "xor_eq",      "std",
                                          "monocle",       "test"};

std::string replace_all(std::string text, std::string_view from, std::string_view to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

std::string upper_case(std::string_view name) {
  std::string upper(name);
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return upper;
}

std::string class_name(std::string_view name) {
  std::string camel;
  bool start = true;
  for (const char c : name) {
    if (c == '_') {
      start = true;
      continue;
    }
    camel += start ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    start = false;
  }
  return camel + "Agent";
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

bool is_empty_folder(const std::filesystem::path& path) {
  std::error_code error;
  return std::filesystem::is_directory(path, error) && std::filesystem::is_empty(path, error);
}

}  // namespace

std::optional<std::string> agent_name_problem(std::string_view name) {
  if (name.empty()) return "it is empty";
  if (name.size() > 64) return "it is longer than 64 characters";
  if (name.front() < 'a' || name.front() > 'z') {
    return "it must start with a lower-case letter a-z";
  }
  for (const char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) {
      return "it may hold only lower-case letters a-z, digits and _ (the agent id's rule)";
    }
  }
  if (name.find("__") != std::string_view::npos) {
    return "a doubled underscore is reserved in C++";
  }
  if (std::find(std::begin(kKeywords), std::end(kKeywords), name) != std::end(kKeywords)) {
    return "it is a C++ keyword or a namespace the generated code uses";
  }
  return std::nullopt;
}

std::string fill_placeholders(std::string text, std::string_view name) {
  text = replace_all(std::move(text), "{{ClassName}}", class_name(name));
  text = replace_all(std::move(text), "{{NAME}}", upper_case(name));
  return replace_all(std::move(text), "{{name}}", name);
}

std::size_t write_agent_project(const std::filesystem::path& template_dir,
                                const std::filesystem::path& out, std::string_view name) {
  namespace fs = std::filesystem;
  const fs::path target = fs::absolute(out).lexically_normal();
  // Appended piece by piece: g++ 12 sees a false overlap (-Wrestrict) in "." + name.
  std::string staging_name = ".";
  staging_name += target.filename().string();
  staging_name += ".new";
  const fs::path staging = target.parent_path() / staging_name;
  fs::remove_all(staging);
  fs::create_directories(staging);
  std::size_t written = 0;
  try {
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(template_dir)) {
      const fs::path relative = fs::relative(entry.path(), template_dir);
      if (entry.is_directory()) {
        fs::create_directories(staging / relative);
      } else if (entry.is_regular_file()) {
        fs::create_directories((staging / relative).parent_path());
        write_file(staging / relative, fill_placeholders(read_file(entry.path()), name));
        ++written;
      }
    }
    // rename(2) replaces an empty folder, never one with something in it.
    if (fs::exists(target) && !is_empty_folder(target)) {
      throw std::runtime_error(target.string() + " was filled while the project was written");
    }
    fs::rename(staging, target);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(staging, ignored);
    throw;
  }
  return written;
}

}  // namespace monocle::app
