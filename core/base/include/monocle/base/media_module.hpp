// The media module, <prefix>/lib/monocle/libmonocle_media.so: the code that
// needs OpenCV's videoio and imgcodecs and GStreamer (the frame sources, the
// overlay's video writer, picture files). Those libraries bring in some 220
// shared objects that take a quarter of a second to load; the module is
// opened the first time a run needs it, so that `monocle check`, `plugins`
// and `--version` start without them (docs/architecture.md, "Media module").
// Internal to one build: the host's roles (hardware, view) and the module
// share their interfaces' headers.
#ifndef MONOCLE_BASE_MEDIA_MODULE_HPP
#define MONOCLE_BASE_MEDIA_MODULE_HPP

#include <filesystem>

namespace monocle {

// Where the module is looked for: lib/monocle beside the executable's bin/
// (installed_bin_folder), in the build tree as in an install.
std::filesystem::path media_module_file();

// The address of the module's function `symbol`, loading the module on the
// first call (thread-safe; it stays loaded until the process ends). Throws
// InputError naming the file when the module is missing, does not load or
// lacks the function.
void* media_module_symbol(const char* symbol);

}  // namespace monocle

#endif
