#include "monocle/eval/manifest.hpp"

#include <algorithm>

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

// Manifests that include manifests: deep enough for a suite of suites,
// shallow enough that a manifest including itself stops at once.
constexpr int kMaxIncludeDepth = 4;

class ManifestReader {
 public:
  explicit ManifestReader(std::filesystem::path file, int depth = 0)
      : file_(std::move(file)), depth_(depth) {
    base_ = file_.has_parent_path() ? file_.parent_path() : std::filesystem::path(".");
  }

  EvalManifest read() {
    // Bounded and regular like the ontology (base/input_file.hpp).
    return parse(read_input_file(file_, "manifest", "--manifest", kMaxConfigBytes));
  }

  EvalManifest parse(const std::string& text) {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& error) {
      throw InputError({Diagnostic{file_, SourceMark{error.mark.line + 1, error.mark.column + 1},
                                   "not valid YAML: " + error.msg}});
    }
    EvalManifest manifest{file_, {}};
    if (!root.IsMap() || (!root["clips"] && !root["include"])) {
      error(mark_of(root), "the manifest must be a map with a 'clips:' list (or 'include:')");
    } else {
      for (const auto& entry : root) {
        const std::optional<std::string> name = key_of(entry.first);
        if (!name) continue;
        const std::string& key = *name;
        if (key != "clips" && key != "include")
          error(mark_of(entry.first),
                "unknown key '" + key + "'; the top-level keys are 'clips' and 'include'");
      }
      if (const YAML::Node clips = root["clips"]) {
        if (!clips.IsSequence() || clips.size() == 0) {
          error(mark_of(clips), "'clips' must be a non-empty list of clips (name, source, ...)");
        } else {
          for (const YAML::Node& node : clips) {
            if (auto clip = read_clip(node)) add(manifest, std::move(*clip), node);
          }
        }
      }
      if (const YAML::Node includes = root["include"]) read_includes(includes, manifest);
    }
    if (!problems_.empty()) throw InputError(std::move(problems_));
    return manifest;
  }

 private:
  void add(EvalManifest& manifest, EvalClip clip, const YAML::Node& node) {
    if (!names_.insert(clip.name).second) {
      error(mark_of(node), "clip name '" + clip.name + "' is used twice; names must be unique");
      return;
    }
    manifest.clips.push_back(std::move(clip));
  }

  // include: [{manifest: other.yaml, set: train}, ...]: the other manifest's
  // clips, each put in `set` when it is given.
  void read_includes(const YAML::Node& includes, EvalManifest& manifest) {
    if (!includes.IsSequence() || includes.size() == 0) {
      error(mark_of(includes), "'include' must be a non-empty list of {manifest: FILE, set: NAME}");
      return;
    }
    for (const YAML::Node& item : includes) {
      if (!item.IsMap() || !item["manifest"]) {
        error(mark_of(item),
              "each 'include' entry needs 'manifest: FILE' (and may give 'set: NAME')");
        continue;
      }
      std::optional<std::string> set;
      bool valid = true;
      for (const auto& entry : item) {
        const std::optional<std::string> name = key_of(entry.first);
        if (!name) {
          valid = false;
          continue;
        }
        const std::string& key = *name;
        if (key == "set") {
          set = scalar(entry.second, key);
          valid = valid && set.has_value() && is_clip_name(*set);
          if (set && !is_clip_name(*set))
            error(mark_of(entry.second),
                  "set name '" + *set + "' must use letters, digits, '_', '-' or '.'");
        } else if (key != "manifest") {
          error(mark_of(entry.first),
                "unknown include key '" + key + "'; valid keys: manifest, set");
          valid = false;
        }
      }
      const std::optional<std::string> text = scalar(item["manifest"], "manifest");
      if (!text || !valid) continue;
      if (depth_ + 1 > kMaxIncludeDepth) {
        error(
            mark_of(item),
            fmt::format("manifests include each other more than {} deep (does one include itself?)",
                        kMaxIncludeDepth));
        continue;
      }
      try {
        EvalManifest included = ManifestReader(resolve(*text), depth_ + 1).read();
        for (EvalClip& clip : included.clips) {
          if (set) clip.set = set;
          add(manifest, std::move(clip), item);
        }
      } catch (const InputError& failure) {
        for (const Diagnostic& diagnostic : failure.diagnostics()) problems_.push_back(diagnostic);
        error(mark_of(item), "in the manifest included here");
      }
    }
  }

  void error(SourceMark mark, std::string message) {
    problems_.push_back(Diagnostic{file_, mark, std::move(message)});
  }

  [[nodiscard]] std::filesystem::path resolve(const std::string& text) const {
    const std::filesystem::path path(text);
    return path.is_absolute() ? path : (base_ / path).lexically_normal();
  }

  // A map key as text. YAML allows a list or a map as a key (`? [a, b]`),
  // which yaml-cpp cannot convert to a string: it throws BadConversion, which
  // is not the InputError callers expect (found by fuzz_manifest).
  std::optional<std::string> key_of(const YAML::Node& key) {
    if (key.IsScalar()) return key.Scalar();
    error(mark_of(key), "a key must be a name, not a list, a map or nothing");
    return std::nullopt;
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
      const std::optional<std::string> key_name = key_of(entry.first);
      if (!key_name) continue;
      const std::string& key = *key_name;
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
      } else if (key == "set") {
        if (const auto name = scalar(value, key)) {
          if (is_clip_name(*name)) {
            clip.set = *name;
          } else {
            error(mark_of(value),
                  "set name '" + *name +
                      "' must use letters, digits, '_', '-' or '.' (e.g. train, report)");
          }
        }
      } else if (key == "fps") {
        if (const auto fps = number(value, key, 0.01, 1000.0)) clip.fps = *fps;
      } else if (key == "pitch") {
        if (const auto pitch = number(value, key, -90.0, 90.0))
          clip.pitch_deg = static_cast<float>(*pitch);
      } else {
        error(mark_of(entry.first),
              "unknown clip key '" + key +
                  "'; valid keys: name, set, source, fps, labels, imu, pitch, camera");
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
  int depth_ = 0;
  std::filesystem::path base_;
  Diagnostics problems_;
  std::set<std::string> names_;
};

}  // namespace

EvalManifest read_manifest(const std::filesystem::path& file) {
  return ManifestReader(file).read();
}

EvalManifest parse_manifest(const std::string& text, const std::filesystem::path& file) {
  return ManifestReader(file).parse(text);
}

void keep_set(EvalManifest& manifest, const std::string& set) {
  std::vector<std::string> sets;
  for (const EvalClip& clip : manifest.clips) {
    const std::string name = clip.set.value_or("(none)");
    if (std::find(sets.begin(), sets.end(), name) == sets.end()) sets.push_back(name);
  }
  std::erase_if(manifest.clips, [&](const EvalClip& clip) { return clip.set != set; });
  if (manifest.clips.empty()) {
    throw InputError({Diagnostic{manifest.file,
                                 {},
                                 fmt::format("--set {}: no clip of the manifest is in that set; "
                                             "its clips' sets: {}",
                                             set, fmt::join(sets, ", "))}});
  }
}

}  // namespace monocle
