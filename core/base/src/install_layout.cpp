#include "monocle/base/install_layout.hpp"

#include <dlfcn.h>
#include <sys/auxv.h>

#include <system_error>

namespace monocle {
namespace {

// An address inside whichever object (executable or shared library) this
// code was linked into.
const char kAnchor = 0;

// The object that holds `address`, as dladdr() finds it.
bool object_of(const void* address, Dl_info& info) {
  return dladdr(address, &info) != 0 && info.dli_fbase != nullptr;
}

}  // namespace

std::filesystem::path installed_bin_folder() {
  std::error_code error;
  // AT_PHDR points into the executable's first segment: when it and this
  // code have the same base, this code is the executable's.
  Dl_info self{};
  Dl_info executable{};
  const bool in_library =
      object_of(&kAnchor, self) &&
      // The auxiliary vector gives the executable's program headers as an
      // address in an integer: a pointer is what dladdr takes.
      // NOLINTNEXTLINE(performance-no-int-to-ptr)
      object_of(reinterpret_cast<const void*>(getauxval(AT_PHDR)), executable) &&
      self.dli_fbase != executable.dli_fbase && self.dli_fname != nullptr;
  if (in_library) {
    const std::filesystem::path library = std::filesystem::canonical(self.dli_fname, error);
    if (!error) return (library.parent_path() / MONOCLE_LIBDIR_TO_BINDIR).lexically_normal();
  }
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::current_path() : exe.parent_path();
}

std::filesystem::path installed_share_folder() {
  return (installed_bin_folder() / ".." / "share" / "monocle").lexically_normal();
}

}  // namespace monocle
