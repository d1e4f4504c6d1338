// What the media module (core/media) hands the hardware role: the concrete
// frame sources. Internal to one build of monocle, not an ABI: the module and
// the host are built together from the same headers; the sizes recorded here
// catch a module from another build before a call with the wrong layout.
#ifndef MONOCLE_HARDWARE_SRC_MEDIA_SOURCES_HPP
#define MONOCLE_HARDWARE_SRC_MEDIA_SOURCES_HPP

#include "monocle/hardware/frame_source.hpp"

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

namespace monocle::detail {

struct MediaSources {
  std::size_t options_size = sizeof(SourceOptions);
  std::size_t frame_size = sizeof(CapturedFrame);
  std::unique_ptr<FrameSource> (*open_video_file)(const std::filesystem::path&,
                                                  const SourceOptions&) = nullptr;
  std::unique_ptr<FrameSource> (*open_image_folder)(const std::filesystem::path&,
                                                    const SourceOptions&) = nullptr;
  std::unique_ptr<FrameSource> (*open_live_source)(const std::string&,
                                                   const SourceOptions&) = nullptr;
};

// The module's one function for the hardware role: extern "C" const
// MediaSources* monocle_media_sources().
inline constexpr const char* kMediaSourcesSymbol = "monocle_media_sources";

}  // namespace monocle::detail

#endif
