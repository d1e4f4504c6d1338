// The concrete frame sources, from the media module (frame_source_detail.hpp).
#include "frame_source_detail.hpp"
#include "media_sources.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/base/media_module.hpp"

namespace monocle::detail {
namespace {

using SourcesFunction = const MediaSources* (*)();

const MediaSources& media_sources() {
  static const MediaSources* const sources = [] {
    const auto get = reinterpret_cast<SourcesFunction>(media_module_symbol(kMediaSourcesSymbol));
    const MediaSources* found = get();
    const MediaSources expected{};
    if (found == nullptr || found->options_size != expected.options_size ||
        found->frame_size != expected.frame_size) {
      throw InputError({Diagnostic{
          media_module_file(), {}, "monocle's media module is from another build: reinstall it"}});
    }
    return found;
  }();
  return *sources;
}

}  // namespace

std::unique_ptr<FrameSource> open_video_file(const std::filesystem::path& file,
                                             const SourceOptions& options) {
  return media_sources().open_video_file(file, options);
}

std::unique_ptr<FrameSource> open_image_folder(const std::filesystem::path& folder,
                                               const SourceOptions& options) {
  return media_sources().open_image_folder(folder, options);
}

std::unique_ptr<FrameSource> open_live_source(const std::string& source,
                                              const SourceOptions& options) {
  return media_sources().open_live_source(source, options);
}

}  // namespace monocle::detail
