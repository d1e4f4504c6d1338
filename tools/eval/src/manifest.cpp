#include "monocle/eval/manifest.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/base/input_file.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <set>

namespace monocle {
namespace {

SourceMark mark_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null() || mark.line < 0) return {};
  return SourceMark{mark.line + 1, mark.column + 1};
}

bool is_clip_name(const std::string& name) {
  if (name.empty()) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return name != "." && name != "..";
}

class ManifestReader {
 public:
  explicit ManifestReader(std::filesystem::path file) : file_(std::move(file)) {
    base_ = file_.has_parent_path() ? file_.parent_path() : std::filesystem::path(".");
  }

  EvalManifest read() {
    // Bounded and regular like the ontology (base/input_file.hpp).
    const std::string text = read_input_file(file_, "manifest", "--manifest", kMaxConfigBytes);
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& error) {
      throw InputError({Diagnostic{file_, SourceMark{error.mark.line + 1, error.mark.column + 1},
                                   "not valid YAML: " + error.msg}});
    }
    EvalManifest manifest{file_, {}};
    if (!root.IsMap() || !root["clips"]) {
      error(mark_of(root), "the manifest must be a map with a 'clips:' list");
    } else {
      for (const auto& entry : root) {
        const auto key = entry.first.as<std::string>();
        if (key != "clips")
          error(mark_of(entry.first),
                "unknown key '" + key + "'; the only top-level key is 'clips'");
      }
      const YAML::Node clips = root["clips"];
      if (!clips.IsSequence() || clips.size() == 0) {
        error(mark_of(clips), "'clips' must be a non-empty list of clips (name, source, ...)");
      } else {
        std::set<std::string> names;
        for (const YAML::Node& node : clips) {
          if (auto clip = read_clip(node)) {
            if (!names.insert(clip->name).second) {
              error(mark_of(node),
                    "clip name '" + clip->name + "' is used twice; names must be unique");
            }
            manifest.clips.push_back(std::move(*clip));
          }
        }
      }
    }
    if (!problems_.empty()) throw InputError(std::move(problems_));
    return manifest;
  }

 private:
  void error(SourceMark mark, std::string message) {
    problems_.push_back(Diagnostic{file_, mark, std::move(message)});
  }

  [[nodiscard]] std::filesystem::path resolve(const std::string& text) const {
    const std::filesystem::path path(text);
    return path.is_absolute() ? path : (base_ / path).lexically_normal();
  }

  std::optional<std::string> scalar(const YAML::Node& value, const std::string& key) {
    if (!value.IsScalar() || value.as<std::string>().empty()) {
      error(mark_of(value), "'" + key + "' must be a non-empty text value");
      return std::nullopt;
    }
    return value.as<std::string>();
  }

  std::optional<double> number(const YAML::Node& value, const std::string& key, double low,
                               double high) {
    double parsed = 0.0;
    if (!value.IsScalar() || !YAML::convert<double>::decode(value, parsed) ||
        !(parsed >= low && parsed <= high)) {
      error(mark_of(value), fmt::format("'{}' must be a number within {}..{}", key, low, high));
      return std::nullopt;
    }
    return parsed;
  }

  std::optional<EvalClip> read_clip(const YAML::Node& node) {
    if (!node.IsMap()) {
      error(mark_of(node), "each clip must be a map with at least 'name' and 'source'");
      return std::nullopt;
    }
    const size_t errors_before = problems_.size();
    EvalClip clip;
    clip.line = mark_of(node).line;
    bool has_source = false;
    for (const auto& entry : node) {
      const auto key = entry.first.as<std::string>();
      const YAML::Node& value = entry.second;
      if (key == "name") {
        if (const auto name = scalar(value, key)) {
          if (is_clip_name(*name)) {
            clip.name = *name;
          } else {
            error(mark_of(value),
                  "clip name '" + *name +
                      "' must use letters, digits, '_', '-' or '.' (it names files)");
          }
        }
      } else if (key == "source") {
        if (const auto text = scalar(value, key)) {
          clip.source = resolve(*text);
          has_source = true;
        }
      } else if (key == "labels") {
        if (const auto text = scalar(value, key)) clip.labels = resolve(*text);
      } else if (key == "imu") {
        if (const auto text = scalar(value, key)) clip.imu = resolve(*text);
      } else if (key == "camera") {
        if (const auto text = scalar(value, key)) clip.camera = resolve(*text);
      } else if (key == "fps") {
        if (const auto fps = number(value, key, 0.01, 1000.0)) clip.fps = *fps;
      } else if (key == "pitch") {
        if (const auto pitch = number(value, key, -90.0, 90.0))
          clip.pitch_deg = static_cast<float>(*pitch);
      } else {
        error(mark_of(entry.first),
              "unknown clip key '" + key +
                  "'; valid keys: name, source, fps, labels, imu, pitch, camera");
      }
    }
    if (clip.name.empty() && problems_.size() == errors_before)
      error(mark_of(node), "clip has no 'name'");
    if (!has_source && problems_.size() == errors_before)
      error(mark_of(node), "clip '" + clip.name + "' has no 'source'");
    if (clip.imu && clip.pitch_deg) {
      error(mark_of(node["pitch"]),
            "clip '" + clip.name + "' gives both 'imu' and 'pitch'; keep one");
    }
    if (problems_.size() != errors_before) return std::nullopt;
    return clip;
  }

  std::filesystem::path file_;
  std::filesystem::path base_;
  Diagnostics problems_;
};

}  // namespace

EvalManifest read_manifest(const std::filesystem::path& file) {
  return ManifestReader(file).read();
}

}  // namespace monocle
