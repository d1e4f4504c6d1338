// The concrete frame sources open_frame_source picks from. They live in the
// media module (core/media, lib/monocle/libmonocle_media.so) with the OpenCV
// videoio/imgcodecs and GStreamer code they need; these forward to it
// (frame_source_module.cpp), loading it on first use. Not part of the public
// interface (open_frame_source is).
#ifndef MONOCLE_HARDWARE_SRC_FRAME_SOURCE_DETAIL_HPP
#define MONOCLE_HARDWARE_SRC_FRAME_SOURCE_DETAIL_HPP

#include "monocle/hardware/frame_source.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace monocle::detail {

// The concrete sources. Each throws InputError when it cannot start, or when
// the media module cannot be loaded.
std::unique_ptr<FrameSource> open_video_file(const std::filesystem::path& file,
                                             const SourceOptions& options);
std::unique_ptr<FrameSource> open_image_folder(const std::filesystem::path& folder,
                                               const SourceOptions& options);
std::unique_ptr<FrameSource> open_live_source(const std::string& source,
                                              const SourceOptions& options);

}  // namespace monocle::detail

#endif
