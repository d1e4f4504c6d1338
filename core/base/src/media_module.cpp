#include "monocle/base/media_module.hpp"

#include "monocle/base/diagnostics.hpp"
#include "monocle/base/install_layout.hpp"

#include <dlfcn.h>
#include <spdlog/spdlog.h>

#include <string>

namespace monocle {
namespace {

// One dlopen()ed module, closed when the handle goes. RTLD_NODELETE keeps the
// code mapped even then: objects it made (a frame source, an exception in
// flight) may outlive the handle during the process's exit. RTLD_LAZY, as
// the executable's own libraries are bound: RTLD_NOW would bind every
// function of the ~230 libraries the module brings, used or not (the module
// itself is linked with -z defs, so nothing it calls is missing).
class LoadedModule {
 public:
  explicit LoadedModule(std::filesystem::path file) : file_(std::move(file)) {
    spdlog::debug("media module: loading {}", file_.string());
    // Assigned here, not in the initializer list: the load step is logged
    // before the attempt, as every load step is.
    handle_ = dlopen(  // NOLINT(cppcoreguidelines-prefer-member-initializer)
        file_.c_str(), RTLD_LAZY | RTLD_LOCAL | RTLD_NODELETE);
    if (handle_ == nullptr) {
      const char* why = dlerror();
      throw InputError({Diagnostic{
          file_,
          {},
          std::string("cannot load monocle's media module (video, image and GStreamer "
                      "sources, the overlay video): ") +
              (why != nullptr ? why : "unknown reason") +
              "; reinstall monocle, or build the target monocle_media in a build tree"}});
    }
    spdlog::debug("media module: loaded {}", file_.string());
  }
  LoadedModule(const LoadedModule&) = delete;
  LoadedModule& operator=(const LoadedModule&) = delete;
  LoadedModule(LoadedModule&&) = delete;
  LoadedModule& operator=(LoadedModule&&) = delete;
  ~LoadedModule() { dlclose(handle_); }

  [[nodiscard]] void* symbol(const char* name) const {
    void* address = dlsym(handle_, name);
    if (address == nullptr) {
      throw InputError({Diagnostic{file_,
                                   {},
                                   std::string("monocle's media module has no function ") + name +
                                       "; it is from another build of monocle: reinstall it"}});
    }
    spdlog::debug("media module: found {}", name);
    return address;
  }

 private:
  std::filesystem::path file_;
  void* handle_ = nullptr;
};

}  // namespace

std::filesystem::path media_module_file() {
  return (installed_bin_folder() / ".." / "lib" / "monocle" / "libmonocle_media.so")
      .lexically_normal();
}

void* media_module_symbol(const char* symbol) {
  // A throwing initialisation is retried by the next call.
  static const LoadedModule module(media_module_file());
  return module.symbol(symbol);
}

}  // namespace monocle
